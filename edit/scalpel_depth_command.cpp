#include "edit/scalpel_depth_command.h"

#include <stdexcept>

#include "edit/property_command.h"
#include "io/planning_setups_file.h"
#include "io/scene_values.h"
#include "planning/scalpel_path.h"
#include "scene/scene_objects.h"

namespace dovetail {
namespace {

const ScalpelPath* pathOf(const Scene& scene, ObjectId mesh) {
    for (const ScalpelPath& path : scene.scalpelPaths)
        if (path.mesh == mesh) return &path;
    return nullptr;
}

ScalpelPath& pathOf(Scene& scene, ObjectId mesh) {
    for (ScalpelPath& path : scene.scalpelPaths)
        if (path.mesh == mesh) return path;
    throw std::invalid_argument("scalpel depth: no scalpel path has the mesh id " + std::to_string(mesh));
}

}  // namespace

SetScalpelDepth::SetScalpelDepth(ObjectId mesh, double depth, std::optional<glm::dmat4> transform)
    : Command(true), mesh_(mesh), depth_(depth), transform_(transform) {}

std::string SetScalpelDepth::name(const Scene& scene) const {
    const Mesh* mesh = findMesh(scene, mesh_);
    return "Advance '" + (mesh ? mesh->name : std::string("?")) + "'";
}

glm::dmat4 SetScalpelDepth::poseIn(const Scene& scene) const {
    return transform_ ? *transform_ : scalpelPose(*pathOf(scene, mesh_), depth_);
}

void SetScalpelDepth::check(const Scene& scene) const {
    if (!findMesh(scene, mesh_))
        throw std::invalid_argument("scalpel depth: no mesh has the id " + std::to_string(mesh_));
    const ScalpelPath* path = pathOf(scene, mesh_);
    if (!path) throw std::invalid_argument("scalpel depth: no scalpel path has the mesh id " + std::to_string(mesh_));
    // By round trip through the plan's own reader, like every command's value.
    try {
        nlohmann::json written = depth_;
        if (readScalpelDepth(JsonFields(written, "depth", "scalpel depth"), *path) != depth_)
            throw std::invalid_argument("scalpel depth: the depth does not read back as itself");
        if (transform_) {
            nlohmann::json matrix = transformJson(*transform_);
            if (readTransform(JsonFields(matrix, "transform", "scalpel depth")) != *transform_)
                throw std::invalid_argument("scalpel depth: the transform does not read back as itself");
        }
    } catch (const InputError& error) {
        throw std::invalid_argument(error.what());
    }
}

bool SetScalpelDepth::isNoOp(const Scene& scene) const {
    return pathOf(scene, mesh_)->depth == depth_ && findMesh(scene, mesh_)->transform == poseIn(scene);
}

void SetScalpelDepth::apply(Scene& scene) {
    ScalpelPath& path = pathOf(scene, mesh_);
    Mesh& mesh = *findMesh(scene, mesh_);
    depthBefore_ = path.depth;
    transformBefore_ = mesh.transform;
    glm::dmat4 pose = poseIn(scene);
    path.depth = depth_;
    mesh.transform = pose;
}

void SetScalpelDepth::revert(Scene& scene) {
    pathOf(scene, mesh_).depth = depthBefore_;
    findMesh(scene, mesh_)->transform = transformBefore_;
}

std::unique_ptr<Command> SetScalpelDepth::inverse() const {
    return std::make_unique<SetScalpelDepth>(mesh_, depthBefore_, transformBefore_);
}

bool SetScalpelDepth::mergeWith(const Command& later) {
    auto* same = dynamic_cast<const SetScalpelDepth*>(&later);
    if (!same || same->mesh_ != mesh_) return false;
    depth_ = same->depth_;
    transform_ = same->transform_;
    return true;
}

void SetScalpelDepth::reportChanges(ChangeReport& report) const { report.addObject(mesh_, Change::Placement); }

nlohmann::json SetScalpelDepth::toJson(const Scene& scene) const {
    nlohmann::json event{{"scalpel", findMesh(scene, mesh_)->name}, {"depth", depth_}};
    if (transform_) event["transform"] = transformJson(*transform_);
    return event;
}

void addScalpelDepthCommand(CommandRegistry& registry) {
    CommandRegistry::Type type;
    // Its own object key: a path is named by its mesh, but its keys are not the mesh's.
    type.object = "scalpel";
    type.keys = {"depth", "transform"};
    type.read = [](const JsonFields& event, const Scene& scene) -> std::unique_ptr<Command> {
        JsonFields name = event.child("scalpel");
        ObjectId mesh = objectNamed<Mesh>(name, scene);
        const ScalpelPath* path = pathOf(scene, mesh);
        if (!path) name.fail("mesh '" + name.string() + "' has no scalpel path");
        if (!event.has("depth")) event.fail("expected 'depth'");
        double depth = readScalpelDepth(event.child("depth"), *path);
        std::optional<glm::dmat4> transform;
        if (event.has("transform")) transform = readTransform(event.child("transform"));
        return std::make_unique<SetScalpelDepth>(mesh, depth, transform);
    };
    registry.add(std::move(type));
}

}  // namespace dovetail
