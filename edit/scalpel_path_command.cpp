#include "edit/scalpel_path_command.h"

#include <algorithm>
#include <stdexcept>

#include "edit/property_command.h"
#include "io/input_error.h"
#include "io/planning_setups_file.h"
#include "io/scene_values.h"
#include "planning/scalpel_path.h"
#include "scene/scene_objects.h"

namespace dovetail {
namespace {

std::optional<size_t> pathIndex(const Scene& scene, ObjectId mesh) {
    for (size_t i = 0; i < scene.scalpelPaths.size(); ++i)
        if (scene.scalpelPaths[i].mesh == mesh) return i;
    return std::nullopt;
}

// As the plan writes it (ordered keys), as a session event holds it.
nlohmann::json pathJson(const Scene& scene, const ScalpelPath& path) {
    return nlohmann::json::parse(scalpelPathJson(scene, path).dump());
}

}  // namespace

std::unique_ptr<EditScalpelPath> EditScalpelPath::set(const ScalpelPath& path, std::optional<size_t> at) {
    return std::make_unique<EditScalpelPath>(path.mesh, path, std::nullopt, at);
}

std::unique_ptr<EditScalpelPath> EditScalpelPath::remove(ObjectId mesh) {
    return std::make_unique<EditScalpelPath>(mesh, std::nullopt, std::nullopt, std::nullopt);
}

EditScalpelPath::EditScalpelPath(ObjectId mesh, std::optional<ScalpelPath> path, std::optional<glm::dmat4> transform,
                                 std::optional<size_t> at)
    : Command(true), mesh_(mesh), after_(std::move(path)), transform_(transform), at_(at) {}

std::string EditScalpelPath::name(const Scene& scene) const {
    const Mesh* mesh = findMesh(scene, mesh_);
    const std::string quoted = "'" + (mesh ? mesh->name : std::string("?")) + "'";
    if (!after_) return "Remove the path of " + quoted;
    // Once applied, by what it replaced (the undo menu asks after); before, by the scene.
    const bool adds = applied_ ? !before_ : !pathIndex(scene, mesh_);
    return (adds ? "Add a path for " : "Edit the path of ") + quoted;
}

glm::dmat4 EditScalpelPath::poseIn(const Scene& scene) const {
    if (transform_) return *transform_;
    if (after_) return scalpelPose(*after_);
    return findMesh(scene, mesh_)->transform;
}

void EditScalpelPath::check(const Scene& scene) const {
    if (!findMesh(scene, mesh_))
        throw std::invalid_argument("scalpel path: no mesh has the id " + std::to_string(mesh_));
    if (!after_) {
        if (!pathIndex(scene, mesh_))
            throw std::invalid_argument("scalpel path: the mesh '" + findMesh(scene, mesh_)->name +
                                        "' has no path to remove");
    } else {
        if (after_->mesh != mesh_) throw std::invalid_argument("scalpel path: the path is of another mesh");
        const ClearanceStructure& structure = after_->structure;
        if (structure.object != kNoObjectId) {
            if (structure.isVolume() ? !findVolume(scene, structure.object) : !findMesh(scene, structure.object))
                throw std::invalid_argument(std::string("scalpel path: no ") +
                                            (structure.isVolume() ? "volume" : "mesh") + " has the id " +
                                            std::to_string(structure.object));
        }
    }
    // By round trip through the plan's own reader, like every command's value.
    try {
        if (after_) {
            nlohmann::json written = pathJson(scene, *after_);
            if (!(readScalpelPath(JsonFields(written, "set", "scalpel path"), scene, mesh_) == *after_))
                throw std::invalid_argument("scalpel path: the path does not read back as itself: " + written.dump());
        }
        if (transform_) {
            nlohmann::json matrix = transformJson(*transform_);
            if (readTransform(JsonFields(matrix, "transform", "scalpel path")) != *transform_)
                throw std::invalid_argument("scalpel path: the transform does not read back as itself");
        }
    } catch (const InputError& error) {
        throw std::invalid_argument(error.what());
    }
}

bool EditScalpelPath::isNoOp(const Scene& scene) const {
    std::optional<size_t> index = pathIndex(scene, mesh_);
    const bool samePath = after_ ? index && scene.scalpelPaths[*index] == *after_ : !index;
    return samePath && findMesh(scene, mesh_)->transform == poseIn(scene);
}

void EditScalpelPath::apply(Scene& scene) {
    Mesh& mesh = *findMesh(scene, mesh_);
    std::vector<ScalpelPath>& paths = scene.scalpelPaths;
    const glm::dmat4 pose = poseIn(scene);
    transformBefore_ = mesh.transform;
    std::optional<size_t> index = pathIndex(scene, mesh_);
    before_ = index ? std::optional<ScalpelPath>(paths[*index]) : std::nullopt;
    if (index) {
        indexBefore_ = *index;
        if (after_) paths[*index] = *after_;
        else paths.erase(paths.begin() + std::ptrdiff_t(*index));
    } else {
        indexBefore_ = std::min(at_.value_or(paths.size()), paths.size());
        paths.insert(paths.begin() + std::ptrdiff_t(indexBefore_), *after_);
    }
    mesh.transform = pose;
    applied_ = true;
}

void EditScalpelPath::revert(Scene& scene) {
    std::vector<ScalpelPath>& paths = scene.scalpelPaths;
    std::optional<size_t> index = pathIndex(scene, mesh_);
    if (before_ && index) paths[*index] = *before_;
    else if (before_) paths.insert(paths.begin() + std::ptrdiff_t(std::min(indexBefore_, paths.size())), *before_);
    else if (index) paths.erase(paths.begin() + std::ptrdiff_t(*index));
    findMesh(scene, mesh_)->transform = transformBefore_;
}

std::unique_ptr<Command> EditScalpelPath::inverse() const {
    return std::make_unique<EditScalpelPath>(mesh_, before_, transformBefore_,
                                             before_ ? std::optional<size_t>(indexBefore_) : std::nullopt);
}

bool EditScalpelPath::mergeWith(const Command& later) {
    // Changes of one path merge (typing its fields); an add or a removal stays its own step.
    auto* same = dynamic_cast<const EditScalpelPath*>(&later);
    if (!same || same->mesh_ != mesh_ || !after_ || !same->after_ || !before_) return false;
    after_ = same->after_;
    transform_ = same->transform_;
    return true;
}

void EditScalpelPath::reportChanges(ChangeReport& report) const { report.addObject(mesh_, Change::Placement); }

nlohmann::json EditScalpelPath::toJson(const Scene& scene) const {
    nlohmann::json event{{"scalpel_path", findMesh(scene, mesh_)->name}};
    if (after_) event["set"] = pathJson(scene, *after_);
    else event["remove"] = true;
    if (transform_) event["transform"] = transformJson(*transform_);
    if (at_) event["at"] = *at_;
    return event;
}

void addScalpelPathCommand(CommandRegistry& registry) {
    CommandRegistry::Type type;
    type.object = "scalpel_path";
    type.keys = {"set", "remove", "transform", "at"};
    type.read = [](const JsonFields& event, const Scene& scene) -> std::unique_ptr<Command> {
        JsonFields name = event.child("scalpel_path");
        ObjectId mesh = objectNamed<Mesh>(name, scene);
        if (event.has("set") == event.has("remove")) event.fail("expected one of 'set' and 'remove'");
        std::optional<ScalpelPath> path;
        if (event.has("set")) {
            JsonFields set = event.child("set");
            if (set.has("mesh")) set.child("mesh").fail("the path's mesh is the event's 'scalpel_path'");
            path = readScalpelPath(set, scene, mesh);
        } else {
            if (!event.child("remove").boolean()) event.child("remove").fail("expected true");
            if (!pathIndex(scene, mesh)) name.fail("mesh '" + name.string() + "' has no scalpel path");
        }
        std::optional<glm::dmat4> transform;
        if (event.has("transform")) transform = readTransform(event.child("transform"));
        std::optional<size_t> at;
        if (event.has("at")) at = size_t(event.child("at").integer(0, 1 << 30));
        return std::make_unique<EditScalpelPath>(mesh, path, transform, at);
    };
    registry.add(std::move(type));
}

}  // namespace dovetail
