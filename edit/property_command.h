#pragma once
// SetProperty<Property>: a command that sets one property of one mesh or
// volume, or of the scene itself, to an absolute value. Every command of
// scene_commands.h is one; a new one is a Property description and one line
// in addSceneCommands. A Property says:
//
//   using Object = Mesh, Volume or Scene;   what the property belongs to
//   using Value = ...;                      compared with ==
//   static constexpr const char* kKind;     "mesh pose": Command::kind
//   static constexpr Change kChange;        what it changes (Mesh, Volume), or
//   static void report(ChangeReport&);      (Scene) what it changes
//   static constexpr bool kUndoStep;        whether it is one by default
//   static std::vector<std::string> keys(); its JSON keys beside the object's
//   static Value get(const Object&);
//   static void set(Object&, const Value&);
//   static std::string name(const std::string& objectName, const Value&);  the menu's words
//   static nlohmann::json toJson(const Value&);  {"transform": [...]}
//   static Value fromJson(const JsonFields& event, const Value& current);  keys left out keep `current`
//
// Its values are checked by writing and reading them as a scene file does
// (io/scene_values.h): a value passes when it reads back as itself, so what the
// document holds can always be saved and loaded again.
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "edit/command.h"
#include "edit/command_registry.h"
#include "io/input_error.h"
#include "scene/scene_objects.h"

namespace dovetail {

// How commands find an object kind and name it in JSON.
template <typename Object>
struct ObjectKind;
template <>
struct ObjectKind<Mesh> {
    static constexpr const char* kKey = "mesh";
    static constexpr const char* kPlural = "meshes";
    static const Mesh* find(const Scene& scene, ObjectId id) { return findMesh(scene, id); }
    static std::vector<size_t> named(const Scene& scene, const std::string& name) { return meshesNamed(scene, name); }
    static const std::vector<Mesh>& all(const Scene& scene) { return scene.meshes; }
};
template <>
struct ObjectKind<Volume> {
    static constexpr const char* kKey = "volume";
    static constexpr const char* kPlural = "volumes";
    static const Volume* find(const Scene& scene, ObjectId id) { return findVolume(scene, id); }
    static std::vector<size_t> named(const Scene& scene, const std::string& name) { return volumesNamed(scene, name); }
    static const std::vector<Volume>& all(const Scene& scene) { return scene.volumes; }
};

template <typename Property>
class SetProperty final : public Command {
public:
    using Object = typename Property::Object;
    using Value = typename Property::Value;
    static constexpr bool kOfScene = std::is_same_v<Object, Scene>;

    // Sets the property of the mesh or volume `object` to `value`.
    SetProperty(ObjectId object, Value value)
        requires(!kOfScene)
        : Command(Property::kUndoStep), object_(object), after_(value), before_(std::move(value)) {}
    // Sets the scene's property to `value`.
    explicit SetProperty(Value value)
        requires(kOfScene)
        : Command(Property::kUndoStep), after_(value), before_(std::move(value)) {}

    ObjectId object() const { return object_; }
    const Value& value() const { return after_; }

    const char* kind() const override { return Property::kKind; }
    std::string name(const Scene& scene) const override {
        if constexpr (kOfScene) return Property::name("", after_);
        else return Property::name(target(scene).name, after_);
    }
    void check(const Scene& scene) const override {
        target(scene);
        std::string label = Property::kKind;
        nlohmann::json written = Property::toJson(after_);
        try {
            if (!(Property::fromJson(JsonFields(written, "", label), after_) == after_))
                throw std::invalid_argument(label + ": the value does not read back as itself: " + written.dump());
        } catch (const InputError& error) {
            throw std::invalid_argument(error.what());
        }
    }
    bool isNoOp(const Scene& scene) const override { return Property::get(target(scene)) == after_; }
    void apply(Scene& scene) override {
        Object& object = target(scene);
        before_ = Property::get(object);
        Property::set(object, after_);
    }
    void revert(Scene& scene) override { Property::set(target(scene), before_); }
    std::unique_ptr<Command> inverse() const override {
        auto inverse = std::make_unique<SetProperty>(*this);
        std::swap(inverse->after_, inverse->before_);
        return inverse;
    }
    bool mergeWith(const Command& later) override {
        auto* same = dynamic_cast<const SetProperty*>(&later);
        if (!same || same->object_ != object_) return false;
        after_ = same->after_;
        return true;
    }
    void reportChanges(ChangeReport& report) const override {
        if constexpr (kOfScene) Property::report(report);
        else report.addObject(object_, Property::kChange);
    }
    nlohmann::json toJson(const Scene& scene) const override {
        nlohmann::json event = Property::toJson(after_);
        if constexpr (!kOfScene) event[ObjectKind<Object>::kKey] = target(scene).name;
        return event;
    }

private:
    const Object& target(const Scene& scene) const {
        if constexpr (kOfScene) {
            return scene;
        } else {
            const Object* found = ObjectKind<Object>::find(scene, object_);
            if (!found)
                throw std::invalid_argument(std::string(Property::kKind) + ": no " + ObjectKind<Object>::kKey +
                                            " has the id " + std::to_string(object_));
            return *found;
        }
    }
    Object& target(Scene& scene) const { return const_cast<Object&>(target(std::as_const(scene))); }

    ObjectId object_ = kNoObjectId;
    Value after_;
    Value before_;  // what apply replaced
};

// The id of the one object `name` (a JSON string) names; fails naming the key
// when none or several have that name.
template <typename Object>
ObjectId objectNamed(const JsonFields& name, const Scene& scene) {
    using Kind = ObjectKind<Object>;
    std::vector<size_t> found = Kind::named(scene, name.string());
    if (found.size() > 1)
        name.fail(std::to_string(found.size()) + " " + Kind::kPlural + " are named '" + name.string() +
                  "': names must be unique to be recorded");
    if (found.empty()) {
        std::string known;
        for (const Object& object : Kind::all(scene)) known += (known.empty() ? "'" : ", '") + object.name + "'";
        name.fail(std::string("no ") + Kind::kKey + " named '" + name.string() + "' (the scene has " +
                  (known.empty() ? "none" : known) + ")");
    }
    return Kind::all(scene)[found.front()].id;
}

// Registers SetProperty<Property> with `registry`.
template <typename Property>
void addPropertyCommand(CommandRegistry& registry) {
    using Object = typename Property::Object;
    CommandRegistry::Type type;
    if constexpr (!std::is_same_v<Object, Scene>) type.object = ObjectKind<Object>::kKey;
    type.keys = Property::keys();
    type.read = [](const JsonFields& event, const Scene& scene) -> std::unique_ptr<Command> {
        if constexpr (std::is_same_v<Object, Scene>) {
            return std::make_unique<SetProperty<Property>>(Property::fromJson(event, Property::get(scene)));
        } else {
            ObjectId id = objectNamed<Object>(event.child(ObjectKind<Object>::kKey), scene);
            const Object& object = *ObjectKind<Object>::find(scene, id);
            return std::make_unique<SetProperty<Property>>(id, Property::fromJson(event, Property::get(object)));
        }
    };
    registry.add(std::move(type));
}

}  // namespace dovetail
