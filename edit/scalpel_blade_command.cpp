#include "edit/scalpel_blade_command.h"

#include <stdexcept>

#include "edit/property_command.h"
#include "io/input_error.h"
#include "io/scene_values.h"
#include "planning/scalpel_path.h"
#include "scene/scene_objects.h"

namespace dovetail {
namespace {

ScalpelPath* pathOf(Scene& scene, ObjectId mesh) {
    for (ScalpelPath& path : scene.scalpelPaths)
        if (path.mesh == mesh) return &path;
    return nullptr;
}
const ScalpelPath* pathOf(const Scene& scene, ObjectId mesh) { return pathOf(const_cast<Scene&>(scene), mesh); }

std::string quotedName(const Scene& scene, ObjectId id) {
    const Mesh* mesh = findMesh(scene, id);
    return "'" + (mesh ? mesh->name : std::string("?")) + "'";
}

}  // namespace

ChangeScalpelBlade::ChangeScalpelBlade(ObjectId oldBlade, ObjectId newBlade, std::optional<glm::dmat4> newBladePose,
                                       std::optional<glm::dmat4> oldBladePose)
    : Command(true), old_(oldBlade), new_(newBlade), newPose_(newBladePose), oldPose_(oldBladePose) {}

std::string ChangeScalpelBlade::name(const Scene& scene) const {
    return "Blade of the path: " + quotedName(scene, new_) + " for " + quotedName(scene, old_);
}

void ChangeScalpelBlade::check(const Scene& scene) const {
    for (ObjectId mesh : {old_, new_})
        if (!findMesh(scene, mesh)) throw std::invalid_argument("scalpel blade: no mesh has the id " + std::to_string(mesh));
    const ScalpelPath* path = pathOf(scene, old_);
    if (!path) throw std::invalid_argument("scalpel blade: " + quotedName(scene, old_) + " has no path");
    if (new_ == old_) throw std::invalid_argument("scalpel blade: " + quotedName(scene, new_) + " is the path's blade already");
    if (pathOf(scene, new_))
        throw std::invalid_argument("scalpel blade: " + quotedName(scene, new_) + " has a path of its own");
    if (!path->structure.isVolume() && path->structure.object == new_)
        throw std::invalid_argument("scalpel blade: " + quotedName(scene, new_) +
                                    " is the structure the path is measured to");
    // Given poses by round trip, as the session writes them.
    for (const auto* pose : {&newPose_, &oldPose_}) {
        if (!*pose) continue;
        const nlohmann::json matrix = transformJson(**pose);
        try {
            if (readTransform(JsonFields(matrix, "transform", "scalpel blade")) != **pose)
                throw std::invalid_argument("scalpel blade: a transform does not read back as itself");
        } catch (const InputError& error) {
            throw std::invalid_argument(error.what());
        }
    }
}

void ChangeScalpelBlade::apply(Scene& scene) {
    ScalpelPath& path = *pathOf(scene, old_);
    Mesh& oldMesh = *findMesh(scene, old_);
    Mesh& newMesh = *findMesh(scene, new_);
    oldBefore_ = oldMesh.transform;
    newBefore_ = newMesh.transform;
    path.mesh = new_;
    newMesh.transform = newPose_ ? *newPose_ : scalpelPose(path);
    if (oldPose_) oldMesh.transform = *oldPose_;
}

void ChangeScalpelBlade::revert(Scene& scene) {
    pathOf(scene, new_)->mesh = old_;
    findMesh(scene, old_)->transform = oldBefore_;
    findMesh(scene, new_)->transform = newBefore_;
}

std::unique_ptr<Command> ChangeScalpelBlade::inverse() const {
    // The path back on the old blade, both meshes where they were.
    return std::make_unique<ChangeScalpelBlade>(new_, old_, oldBefore_, newBefore_);
}

void ChangeScalpelBlade::reportChanges(ChangeReport& report) const {
    report.addObject(old_, Change::Placement);
    report.addObject(new_, Change::Placement);
}

nlohmann::json ChangeScalpelBlade::toJson(const Scene& scene) const {
    nlohmann::json event{{"scalpel_path", findMesh(scene, old_)->name}, {"blade", findMesh(scene, new_)->name}};
    if (newPose_) event["blade_transform"] = transformJson(*newPose_);
    if (oldPose_) event["old_blade_transform"] = transformJson(*oldPose_);
    return event;
}

void addScalpelBladeCommand(CommandRegistry& registry) {
    CommandRegistry::Type type;
    type.object = "scalpel_path";
    type.keys = {"blade", "blade_transform", "old_blade_transform"};
    type.read = [](const JsonFields& event, const Scene& scene) -> std::unique_ptr<Command> {
        ObjectId oldBlade = objectNamed<Mesh>(event.child("scalpel_path"), scene);
        if (!event.has("blade")) event.fail("expected 'blade': the path's new mesh");
        ObjectId newBlade = objectNamed<Mesh>(event.child("blade"), scene);
        std::optional<glm::dmat4> newPose, oldPose;
        if (event.has("blade_transform")) newPose = readTransform(event.child("blade_transform"));
        if (event.has("old_blade_transform")) oldPose = readTransform(event.child("old_blade_transform"));
        return std::make_unique<ChangeScalpelBlade>(oldBlade, newBlade, newPose, oldPose);
    };
    registry.add(std::move(type));
}

}  // namespace dovetail
