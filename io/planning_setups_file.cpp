#include "io/planning_setups_file.h"

#include <cmath>
#include <string>

#include "scene/scene_objects.h"

namespace dovetail {
namespace {

template <typename Object>
const Object& named(const JsonFields& node, const std::vector<Object>& objects, const std::vector<size_t>& found,
                    const char* kind) {
    std::string name = node.string();
    if (found.size() > 1)
        node.fail(std::to_string(found.size()) + " " + kind + "es are named '" + name + "': names must be unique here");
    if (found.empty()) node.fail(std::string("no ") + kind + " named '" + name + "'");
    return objects[found[0]];
}

ObjectId meshNamed(const JsonFields& node, const Scene& scene) {
    return named(node, scene.meshes, meshesNamed(scene, node.string()), "mesh").id;
}

// "volume" and "threshold", or "to_mesh"; with `optional`, neither too.
ClearanceStructure structure(const JsonFields& node, const Scene& scene, bool optional) {
    ClearanceStructure structure;
    if (node.has("volume") && node.has("to_mesh")) node.fail("expected one of 'volume' and 'to_mesh', not both");
    if (node.has("threshold") && !node.has("volume")) node.child("threshold").fail("only a 'volume' has a threshold");
    if (node.has("volume")) {
        JsonFields volume = node.child("volume");
        structure.object = named(volume, scene.volumes, volumesNamed(scene, volume.string()), "volume").id;
        if (!node.has("threshold")) node.fail("expected 'threshold' with 'volume'");
        structure.threshold = node.child("threshold").number();
    } else if (node.has("to_mesh")) {
        structure.object = meshNamed(node.child("to_mesh"), scene);
    } else if (!optional) {
        node.fail("expected 'volume' (with 'threshold') or 'to_mesh'");
    }
    return structure;
}

double nonNegative(const JsonFields& node) {
    double value = node.number();
    if (!(value >= 0)) node.fail("expected a number of at least 0");
    return value;
}

ClearanceBands bands(const JsonFields& node) {
    node.expectObject({"red_below", "amber_below"});
    ClearanceBands bands;
    if (node.has("red_below")) bands.redBelow = nonNegative(node.child("red_below"));
    if (node.has("amber_below")) bands.amberBelow = nonNegative(node.child("amber_below"));
    if (bands.amberBelow < bands.redBelow) node.fail("expected 'amber_below' of at least 'red_below'");
    return bands;
}

const std::string& nameOf(const Scene& scene, ObjectId id) {
    if (const Mesh* mesh = findMesh(scene, id)) return mesh->name;
    return findVolume(scene, id)->name;
}

void writeStructure(const Scene& scene, const ClearanceStructure& structure, nlohmann::ordered_json& node) {
    if (structure.object == kNoObjectId) return;
    if (structure.isVolume()) {
        node["volume"] = nameOf(scene, structure.object);
        node["threshold"] = *structure.threshold;
    } else {
        node["to_mesh"] = nameOf(scene, structure.object);
    }
}

}  // namespace

double readScalpelDepth(const JsonFields& node, const ScalpelPath& path) {
    double depth = node.number();
    double length = glm::length(path.target - path.entry);
    if (!(depth >= 0 && depth <= length))
        node.fail("expected a depth from 0 to the path's length, " + std::to_string(length) + " mm");
    return depth;
}

ScalpelPath readScalpelPath(const JsonFields& node, const Scene& scene, ObjectId mesh) {
    node.expectObject({"mesh", "entry", "target", "depth", "margin", "volume", "threshold", "to_mesh", "profile_samples"});
    ScalpelPath path;
    for (const char* key : {"entry", "target"})
        if (!node.has(key)) node.fail(std::string("expected '") + key + "'");
    path.mesh = mesh;
    path.entry = node.child("entry").vec3();
    path.target = node.child("target").vec3();
    if (!(glm::length(path.target - path.entry) > 0)) node.child("target").fail("equals the entry");
    if (node.has("depth")) path.depth = readScalpelDepth(node.child("depth"), path);
    if (node.has("margin")) path.margin = nonNegative(node.child("margin"));
    path.structure = structure(node, scene, true);
    if (path.structure.object == path.mesh) node.child("to_mesh").fail("is the path's 'mesh' itself");
    if (node.has("profile_samples")) path.profileSamples = node.child("profile_samples").integer(2, 4096);
    return path;
}

nlohmann::ordered_json scalpelPathJson(const Scene& scene, const ScalpelPath& path) {
    nlohmann::ordered_json node;
    node["entry"] = {path.entry.x, path.entry.y, path.entry.z};
    node["target"] = {path.target.x, path.target.y, path.target.z};
    node["depth"] = path.depth;
    node["margin"] = path.margin;
    writeStructure(scene, path.structure, node);
    node["profile_samples"] = path.profileSamples;
    return node;
}

std::vector<ScalpelPath> readScalpelPaths(const JsonFields& list, const Scene& scene) {
    std::vector<ScalpelPath> paths;
    for (size_t i = 0; i < list.arraySize(); ++i) {
        JsonFields node = list.element(i);
        if (!node.has("mesh")) node.fail("expected 'mesh'");
        ScalpelPath path = readScalpelPath(node, scene, meshNamed(node.child("mesh"), scene));
        for (const ScalpelPath& earlier : paths)
            if (earlier.mesh == path.mesh) node.child("mesh").fail("this mesh already has a path: one path a blade");
        paths.push_back(path);
    }
    return paths;
}

nlohmann::ordered_json scalpelPathsJson(const Scene& scene, const std::vector<ScalpelPath>& paths) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const ScalpelPath& path : paths) {
        nlohmann::ordered_json node;
        node["mesh"] = nameOf(scene, path.mesh);
        node.update(scalpelPathJson(scene, path));
        list.push_back(node);
    }
    return list;
}

std::vector<ClearanceSetup> readClearances(const JsonFields& list, const Scene& scene) {
    std::vector<ClearanceSetup> setups;
    for (size_t i = 0; i < list.arraySize(); ++i) {
        JsonFields node = list.element(i);
        node.expectObject({"mesh", "volume", "threshold", "to_mesh", "bands"});
        ClearanceSetup setup;
        if (!node.has("mesh")) node.fail("expected 'mesh'");
        setup.mesh = meshNamed(node.child("mesh"), scene);
        setup.structure = structure(node, scene, false);
        if (setup.structure.object == setup.mesh) node.child("to_mesh").fail("is the 'mesh' itself");
        if (node.has("bands")) setup.bands = bands(node.child("bands"));
        setups.push_back(setup);
    }
    return setups;
}

nlohmann::ordered_json clearancesJson(const Scene& scene, const std::vector<ClearanceSetup>& setups) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const ClearanceSetup& setup : setups) {
        nlohmann::ordered_json node;
        node["mesh"] = nameOf(scene, setup.mesh);
        writeStructure(scene, setup.structure, node);
        node["bands"] = {{"red_below", setup.bands.redBelow}, {"amber_below", setup.bands.amberBelow}};
        list.push_back(node);
    }
    return list;
}

void readPlanningSetups(const JsonFields& root, Scene& scene) {
    if (root.has("clearances")) {
        std::vector<ClearanceSetup> read = readClearances(root.child("clearances"), scene);
        scene.clearances.insert(scene.clearances.end(), read.begin(), read.end());
    }
    if (root.has("scalpel_paths")) {
        std::vector<ScalpelPath> read = readScalpelPaths(root.child("scalpel_paths"), scene);
        scene.scalpelPaths.insert(scene.scalpelPaths.end(), read.begin(), read.end());
    }
}

void writePlanningSetups(const Scene& scene, nlohmann::ordered_json& root) {
    if (!scene.clearances.empty()) root["clearances"] = clearancesJson(scene, scene.clearances);
    if (!scene.scalpelPaths.empty()) root["scalpel_paths"] = scalpelPathsJson(scene, scene.scalpelPaths);
}

}  // namespace dovetail
