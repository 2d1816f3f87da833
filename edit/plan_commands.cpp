#include "edit/plan_commands.h"

#include <algorithm>
#include <stdexcept>
#include <type_traits>

#include "io/input_error.h"
#include "io/plan_objects_json.h"
#include "io/scene_values.h"

namespace dovetail {

std::string MeshRegistrationProperty::name(const std::string& object, const Value&) {
    return "Register '" + object + "'";
}
nlohmann::json MeshRegistrationProperty::toJson(const Value& value) { return {{"registration", transformJson(value)}}; }
MeshRegistrationProperty::Value MeshRegistrationProperty::fromJson(const JsonFields& event, const Value&) {
    return readTransform(event.child("registration"));
}
template class SetProperty<MeshRegistrationProperty>;

namespace {

// How each plan list is found, checked and written.
template <typename Item>
struct PlanList;

template <>
struct PlanList<LandmarkPair> {
    static constexpr const char* kKey = "landmark";
    static constexpr const char* kKinds[3] = {"landmark add", "landmark move", "landmark remove"};
    static std::vector<LandmarkPair>& list(Scene& scene) { return scene.plan.landmarks; }
    static const std::vector<LandmarkPair>& list(const Scene& scene) { return scene.plan.landmarks; }
    static nlohmann::json form(const Scene& scene, const LandmarkPair& pair) { return landmarkJson(scene, pair); }
    static LandmarkPair read(const JsonFields& node, const Scene& scene, const std::string& name) {
        return readLandmark(node, scene, name);
    }
    static std::vector<std::string> moveKeys() { return {"fixed", "moving"}; }
    // A move's JSON form holds the points only: the pair stays on its mesh.
    static bool canMove(const LandmarkPair& from, const LandmarkPair& to) { return from.mesh == to.mesh; }
    static nlohmann::json moveJson(const LandmarkPair& pair) {
        return {{"fixed", vectorJson(pair.fixed)}, {"moving", vectorJson(pair.moving)}};
    }
    static LandmarkPair readMove(const JsonFields& event, LandmarkPair current) {
        if (event.has("fixed")) readPlanPoint(event.child("fixed"), current.fixed);
        if (event.has("moving")) readPlanPoint(event.child("moving"), current.moving);
        return current;
    }
};

template <>
struct PlanList<Measurement> {
    static constexpr const char* kKey = "measurement";
    static constexpr const char* kKinds[3] = {"measurement add", "measurement move", "measurement remove"};
    static std::vector<Measurement>& list(Scene& scene) { return scene.plan.measurements; }
    static const std::vector<Measurement>& list(const Scene& scene) { return scene.plan.measurements; }
    static nlohmann::json form(const Scene&, const Measurement& measurement) { return measurementJson(measurement); }
    static Measurement read(const JsonFields& node, const Scene&, const std::string& name) {
        return readMeasurement(node, name);
    }
    static std::vector<std::string> moveKeys() { return {"points"}; }
    static bool canMove(const Measurement&, const Measurement&) { return true; }
    static nlohmann::json moveJson(const Measurement& measurement) { return measurementJson(measurement); }
    static Measurement readMove(const JsonFields& event, Measurement current) {
        current.points = readMeasurementPoints(event.child("points"));
        return current;
    }
};

template <typename Item>
std::optional<size_t> indexNamed(const std::vector<Item>& list, const std::string& name) {
    auto found = std::find_if(list.begin(), list.end(), [&](const Item& item) { return item.name == name; });
    if (found == list.end()) return std::nullopt;
    return size_t(found - list.begin());
}

}  // namespace

template <typename Item>
EditPlanItem<Item>::EditPlanItem(PlanEdit edit, Item item, std::optional<size_t> at)
    : Command(true), edit_(edit), after_(std::move(item)), before_(after_), at_(at) {}

template <typename Item>
const char* EditPlanItem<Item>::kind() const {
    return PlanList<Item>::kKinds[int(edit_)];
}

template <typename Item>
std::string EditPlanItem<Item>::name(const Scene&) const {
    static const char* const verbs[3] = {"Add ", "Move ", "Remove "};
    return verbs[int(edit_)] + std::string(PlanList<Item>::kKey) + " '" + after_.name + "'";
}

template <typename Item>
void EditPlanItem<Item>::check(const Scene& scene) const {
    using List = PlanList<Item>;
    const std::string label = std::string(kind()) + " '" + after_.name + "'";
    std::optional<size_t> existing = indexNamed(List::list(scene), after_.name);
    if (edit_ == PlanEdit::Add) {
        if (after_.name.empty()) throw std::invalid_argument(label + ": the name is empty");
        if (existing) throw std::invalid_argument(label + ": a " + List::kKey + " of that name exists already");
        if (at_ && *at_ > List::list(scene).size())
            throw std::invalid_argument(label + ": position " + std::to_string(*at_) + " is past the end");
    } else if (!existing) {
        throw std::invalid_argument(label + ": no " + std::string(List::kKey) + " has that name");
    } else if (edit_ == PlanEdit::Move && !List::canMove(List::list(scene)[*existing], after_)) {
        throw std::invalid_argument(label + ": a move keeps the pair's mesh (remove it and add it anew)");
    }
    if (edit_ == PlanEdit::Remove) return;
    // The value must read back as itself, as a plan file would read it.
    nlohmann::json written = List::form(scene, after_);
    try {
        if (!(List::read(JsonFields(written, "", label), scene, after_.name) == after_))
            throw std::invalid_argument(label + ": the value does not read back as itself: " + written.dump());
    } catch (const InputError& error) {
        throw std::invalid_argument(error.what());
    }
}

template <typename Item>
bool EditPlanItem<Item>::isNoOp(const Scene& scene) const {
    if (edit_ != PlanEdit::Move) return false;
    const auto& list = PlanList<Item>::list(scene);
    std::optional<size_t> index = indexNamed(list, after_.name);
    return index && list[*index] == after_;
}

template <typename Item>
void EditPlanItem<Item>::apply(Scene& scene) {
    auto& list = PlanList<Item>::list(scene);
    std::optional<size_t> index = indexNamed(list, after_.name);
    switch (edit_) {
        case PlanEdit::Add:
            list.insert(list.begin() + std::min(at_.value_or(list.size()), list.size()), after_);
            break;
        case PlanEdit::Move:
            before_ = list.at(*index);
            list[*index] = after_;
            break;
        case PlanEdit::Remove:
            before_ = list.at(*index);
            at_ = *index;
            list.erase(list.begin() + *index);
            break;
    }
}

template <typename Item>
void EditPlanItem<Item>::revert(Scene& scene) {
    auto& list = PlanList<Item>::list(scene);
    std::optional<size_t> index = indexNamed(list, after_.name);
    switch (edit_) {
        case PlanEdit::Add: list.erase(list.begin() + *index); break;
        case PlanEdit::Move: list[*index] = before_; break;
        case PlanEdit::Remove: list.insert(list.begin() + std::min(*at_, list.size()), before_); break;
    }
}

template <typename Item>
std::unique_ptr<Command> EditPlanItem<Item>::inverse() const {
    switch (edit_) {
        case PlanEdit::Add: return std::make_unique<EditPlanItem>(PlanEdit::Remove, after_);
        case PlanEdit::Move: return std::make_unique<EditPlanItem>(PlanEdit::Move, before_);
        case PlanEdit::Remove: break;
    }
    return std::make_unique<EditPlanItem>(PlanEdit::Add, before_, at_);
}

template <typename Item>
bool EditPlanItem<Item>::mergeWith(const Command& later) {
    auto* same = dynamic_cast<const EditPlanItem*>(&later);
    if (!same || edit_ != PlanEdit::Move || same->edit_ != PlanEdit::Move || same->after_.name != after_.name)
        return false;
    after_ = same->after_;
    return true;
}

template <typename Item>
nlohmann::json EditPlanItem<Item>::toJson(const Scene& scene) const {
    using List = PlanList<Item>;
    nlohmann::json event;
    switch (edit_) {
        case PlanEdit::Add:
            event["add"] = List::form(scene, after_);
            if (at_) event["add"]["at"] = *at_;
            break;
        case PlanEdit::Move: event = List::moveJson(after_); break;
        case PlanEdit::Remove: event["remove"] = true; break;
    }
    event[List::kKey] = after_.name;
    return event;
}

template class EditPlanItem<LandmarkPair>;
template class EditPlanItem<Measurement>;

template <typename Item>
RenamePlanItem<Item>::RenamePlanItem(std::string from, std::string to)
    : Command(true), from_(std::move(from)), to_(std::move(to)) {}

template <typename Item>
const char* RenamePlanItem<Item>::kind() const {
    return std::is_same_v<Item, LandmarkPair> ? "landmark rename" : "measurement rename";
}

template <typename Item>
std::string RenamePlanItem<Item>::name(const Scene&) const {
    return "Rename " + std::string(PlanList<Item>::kKey) + " '" + from_ + "' to '" + to_ + "'";
}

template <typename Item>
void RenamePlanItem<Item>::check(const Scene& scene) const {
    using List = PlanList<Item>;
    const std::string label = std::string(kind()) + " '" + from_ + "'";
    if (!indexNamed(List::list(scene), from_))
        throw std::invalid_argument(label + ": no " + std::string(List::kKey) + " has that name");
    if (to_.empty()) throw std::invalid_argument(label + ": the new name is empty");
    if (to_ != from_ && indexNamed(List::list(scene), to_))
        throw std::invalid_argument(label + ": a " + std::string(List::kKey) + " named '" + to_ + "' exists already");
}

template <typename Item>
void RenamePlanItem<Item>::apply(Scene& scene) {
    auto& list = PlanList<Item>::list(scene);
    list.at(*indexNamed(list, from_)).name = to_;
}

template <typename Item>
void RenamePlanItem<Item>::revert(Scene& scene) {
    auto& list = PlanList<Item>::list(scene);
    list.at(*indexNamed(list, to_)).name = from_;
}

template <typename Item>
std::unique_ptr<Command> RenamePlanItem<Item>::inverse() const {
    return std::make_unique<RenamePlanItem>(to_, from_);
}

template <typename Item>
nlohmann::json RenamePlanItem<Item>::toJson(const Scene&) const {
    return {{PlanList<Item>::kKey, from_}, {"rename", to_}};
}

template class RenamePlanItem<LandmarkPair>;
template class RenamePlanItem<Measurement>;

namespace {

template <typename Item>
void addPlanItemCommands(CommandRegistry& registry) {
    using List = PlanList<Item>;
    using Edit = EditPlanItem<Item>;
    auto nameOf = [](const JsonFields& event) {
        std::string name = event.child(List::kKey).string();
        if (name.empty()) event.child(List::kKey).fail("expected a name that is not empty");
        return name;
    };
    auto existing = [](const JsonFields& event, const Scene& scene, const std::string& name) {
        std::optional<size_t> index = indexNamed(List::list(scene), name);
        if (!index) event.child(List::kKey).fail(std::string("no ") + List::kKey + " named '" + name + "'");
        return List::list(scene)[*index];
    };
    registry.add({List::kKey, {"add"}, [nameOf](const JsonFields& event, const Scene& scene) -> std::unique_ptr<Command> {
                      JsonFields add = event.child("add");
                      std::optional<size_t> at;
                      if (add.has("at")) at = size_t(add.child("at").integer(0, 1 << 30));
                      return std::make_unique<Edit>(PlanEdit::Add, List::read(add, scene, nameOf(event)), at);
                  }});
    registry.add({List::kKey, List::moveKeys(),
                  [nameOf, existing](const JsonFields& event, const Scene& scene) -> std::unique_ptr<Command> {
                      Item current = existing(event, scene, nameOf(event));
                      return std::make_unique<Edit>(PlanEdit::Move, List::readMove(event, current));
                  }});
    registry.add({List::kKey, {"remove"},
                  [nameOf, existing](const JsonFields& event, const Scene& scene) -> std::unique_ptr<Command> {
                      if (!event.child("remove").boolean()) event.child("remove").fail("expected true");
                      return std::make_unique<Edit>(PlanEdit::Remove, existing(event, scene, nameOf(event)));
                  }});
    registry.add({List::kKey, {"rename"},
                  [nameOf, existing](const JsonFields& event, const Scene& scene) -> std::unique_ptr<Command> {
                      const std::string from = existing(event, scene, nameOf(event)).name;
                      const std::string to = event.child("rename").string();
                      if (to.empty()) event.child("rename").fail("expected a name that is not empty");
                      return std::make_unique<RenamePlanItem<Item>>(from, to);
                  }});
}

}  // namespace

void addPlanCommands(CommandRegistry& registry) {
    addPropertyCommand<MeshRegistrationProperty>(registry);
    addPlanItemCommands<LandmarkPair>(registry);
    addPlanItemCommands<Measurement>(registry);
}

}  // namespace dovetail
