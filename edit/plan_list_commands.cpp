#include "edit/plan_list_commands.h"

#include <stdexcept>
#include <string>

#include "io/input_error.h"
#include "io/plan_objects_json.h"
#include "io/planning_setups_file.h"
#include "scene/scene_objects.h"

namespace dovetail {
namespace {

// The ordered form the plan writes, as a session event holds it.
nlohmann::json plain(const nlohmann::ordered_json& ordered) { return nlohmann::json::parse(ordered.dump()); }

void checkMesh(const Scene& scene, ObjectId mesh, const char* key) {
    if (!findMesh(scene, mesh)) throw std::invalid_argument(std::string(key) + ": no mesh has the id " + std::to_string(mesh));
}

}  // namespace

std::vector<LandmarkPair> LandmarkList::read(const JsonFields& list, const Scene& scene) {
    return readLandmarks(list, scene);
}
nlohmann::json LandmarkList::write(const Scene& scene, const std::vector<Item>& items) {
    return plain(landmarksJson(scene, items));
}
std::vector<Measurement> MeasurementList::read(const JsonFields& list, const Scene&) { return readMeasurements(list); }
nlohmann::json MeasurementList::write(const Scene&, const std::vector<Item>& items) {
    return plain(measurementsJson(items));
}
std::vector<ScalpelPath> ScalpelPathList::read(const JsonFields& list, const Scene& scene) {
    return readScalpelPaths(list, scene);
}
nlohmann::json ScalpelPathList::write(const Scene& scene, const std::vector<Item>& items) {
    return plain(scalpelPathsJson(scene, items));
}

template <typename List>
std::string SetPlanList<List>::name(const Scene&) const {
    if constexpr (std::is_same_v<List, LandmarkList>) return "Set the landmarks";
    else if constexpr (std::is_same_v<List, MeasurementList>) return "Set the measurements";
    else return "Set the scalpel paths";
}

template <typename List>
void SetPlanList<List>::check(const Scene& scene) const {
    // The writers name objects by id: each must be in the scene before the round trip.
    if constexpr (std::is_same_v<List, LandmarkList>) {
        for (const LandmarkPair& pair : after_) checkMesh(scene, pair.mesh, List::kKey);
    } else if constexpr (std::is_same_v<List, ScalpelPathList>) {
        for (const ScalpelPath& path : after_) {
            checkMesh(scene, path.mesh, List::kKey);
            const ClearanceStructure& structure = path.structure;
            if (structure.object != kNoObjectId &&
                (structure.isVolume() ? !findVolume(scene, structure.object) : !findMesh(scene, structure.object)))
                throw std::invalid_argument(std::string(List::kKey) + ": no " +
                                            (structure.isVolume() ? "volume" : "mesh") + " has the id " +
                                            std::to_string(structure.object));
        }
    }
    // By round trip through the plan's own reader, like every command's value.
    try {
        nlohmann::json written = List::write(scene, after_);
        if (!(List::read(JsonFields(written, List::kKey, List::kKey), scene) == after_))
            throw std::invalid_argument(std::string(List::kKey) + ": the list does not read back as itself: " +
                                        written.dump());
    } catch (const InputError& error) {
        throw std::invalid_argument(error.what());
    }
}

template <typename List>
void SetPlanList<List>::apply(Scene& scene) {
    before_ = List::of(scene);
    List::of(scene) = after_;
}

template <typename List>
std::unique_ptr<Command> SetPlanList<List>::inverse() const {
    auto inverse = std::make_unique<SetPlanList>(before_);
    inverse->before_ = after_;
    return inverse;
}

template <typename List>
bool SetPlanList<List>::mergeWith(const Command& later) {
    auto* same = dynamic_cast<const SetPlanList*>(&later);
    if (!same) return false;
    after_ = same->after_;
    return true;
}

template class SetPlanList<LandmarkList>;
template class SetPlanList<MeasurementList>;
template class SetPlanList<ScalpelPathList>;

namespace {

template <typename List>
void addListCommand(CommandRegistry& registry) {
    CommandRegistry::Type type;
    type.object = "";
    type.keys = {List::kKey};
    type.read = [](const JsonFields& event, const Scene& scene) -> std::unique_ptr<Command> {
        return std::make_unique<SetPlanList<List>>(List::read(event.child(List::kKey), scene));
    };
    registry.add(std::move(type));
}

}  // namespace

void addPlanListCommands(CommandRegistry& registry) {
    addListCommand<LandmarkList>(registry);
    addListCommand<MeasurementList>(registry);
    addListCommand<ScalpelPathList>(registry);
}

}  // namespace dovetail
