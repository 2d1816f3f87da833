#include "io/plan_file.h"
#include "io/planning_setups_file.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/input_error.h"
#include "io/plan_objects_json.h"
#include "io/scene_values.h"
#include "io/whole_file.h"

namespace dovetail {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;  // keys in the order written: name and id first

const char* volumeShapeName(VolumeShape shape) {
    switch (shape) {
        case VolumeShape::Box: return "box";
        case VolumeShape::Sphere: return "sphere";
        case VolumeShape::Shell: return "shell";
        case VolumeShape::Noise: return "noise";
    }
    return "box";
}

const char* meshShapeName(MeshShape shape) {
    switch (shape) {
        case MeshShape::Quad: return "quad";
        case MeshShape::Box: return "box";
        case MeshShape::Sphere: return "sphere";
        case MeshShape::Cylinder: return "cylinder";
        case MeshShape::Torus: return "torus";
    }
    return "quad";
}

Json proceduralVolumeJson(const ProceduralVolume& d) {
    Json node{{"kind", volumeShapeName(d.shape)},
              {"dims", {d.dims.x, d.dims.y, d.dims.z}},
              {"spacing", vectorJson(d.spacing)},
              {"value", d.value},
              {"seed", d.seed},
              {"feature_size", d.featureSize}};
    if (d.radius) node["radius"] = *d.radius;
    if (d.thickness) node["thickness"] = *d.thickness;
    return node;
}

Json proceduralMeshJson(const ProceduralMesh& d) {
    return {{"kind", meshShapeName(d.shape)}, {"size", vectorJson(d.size)}, {"radius", d.radius},
            {"tube_radius", d.tubeRadius},    {"height", d.height},         {"segments", d.segments},
            {"rings", d.rings}};
}

// An object without an id (built by code, outside a Document) gets one on reading.
void nameAndId(Json& node, const std::string& name, ObjectId id) {
    node["name"] = name;
    if (id != kNoObjectId) node["id"] = id;
}

// The transform as 4 rows of 4, one a line (the scene file reads either form).
Json matrixRows(const glm::dmat4& transform) {
    Json flat = transformJson(transform), rows = Json::array();
    for (int row = 0; row < 4; ++row)
        rows.push_back({flat[4 * row], flat[4 * row + 1], flat[4 * row + 2], flat[4 * row + 3]});
    return rows;
}

Json volumeJson(const Volume& volume, size_t index, const std::string& planDirectory, const std::string& label) {
    Json node = Json::object();
    nameAndId(node, volume.name, volume.id);
    const VolumeSource& source = volume.source;
    switch (source.kind) {
        case VolumeSource::Kind::File:
            node["file"] = sourceFileNameFrom(source.file, planDirectory);
            if (!source.series.empty()) node["series"] = source.series;
            if (source.spacing) node["spacing"] = vectorJson(*source.spacing);
            break;
        case VolumeSource::Kind::Procedural: node["procedural"] = proceduralVolumeJson(source.procedural); break;
        case VolumeSource::Kind::Memory:
            throw InputError(label, "volumes[" + std::to_string(index) + "]",
                             "volume '" + volume.name + "' was built in memory: it has no file or procedural "
                             "description a plan could reference");
    }
    node["transform"] = matrixRows(volume.transform);
    node["transfer_function"] = transferFunctionJson(volume.transfer);
    node["visible"] = volume.visible;
    node["opacity_scale"] = volume.opacityScale;
    // Only when it differs from unshaded defaults: plans of unshaded scenes stay as they were.
    if (!(volume.shading == VolumeShading{})) node["shading"] = volumeShadingJson(volume.shading);
    return node;
}

Json meshJson(const Mesh& mesh, const std::string& planDirectory) {
    Json node = Json::object();
    nameAndId(node, mesh.name, mesh.id);
    const MeshSource& source = mesh.source;
    if (source.kind == MeshSource::Kind::File) {
        node["file"] = sourceFileNameFrom(source.file, planDirectory);
        if (!source.units.empty()) node["units"] = source.units;
    } else if (source.kind == MeshSource::Kind::Procedural) {
        node["procedural"] = proceduralMeshJson(source.procedural);
    } else {  // written out: the triangles are the source (normals are recomputed on reading)
        Json triangles = Json::array();
        for (const glm::dvec3& p : mesh.positions) triangles.push_back({p.x, p.y, p.z});
        node["triangles"] = triangles;
    }
    node["transform"] = matrixRows(mesh.transform);
    node["color"] = colorJson(mesh.color);
    node["lit"] = mesh.lit;
    node["visible"] = mesh.visible;
    return node;
}

bool isScalar(const Json& value) { return !value.is_object() && !value.is_array(); }
bool isListOfScalars(const Json& value) {
    if (!value.is_array()) return false;
    for (const Json& element : value)
        if (!isScalar(element)) return false;
    return true;
}

// Objects one key a line; a list of numbers on one line, a list of such lists
// one a line (transfer function points, triangles). Numbers as nlohmann writes
// them: the shortest decimal that reads back to the same double.
void print(const Json& value, int indent, std::string& out) {
    std::string inner(indent + 2, ' ');
    if (value.is_object() && !value.empty()) {
        out += "{\n";
        size_t k = 0;
        for (const auto& [key, element] : value.items()) {
            out += inner + Json(key).dump() + ": ";
            print(element, indent + 2, out);
            out += ++k < value.size() ? ",\n" : "\n";
        }
        out += std::string(indent, ' ') + "}";
    } else if (value.is_array() && !value.empty() && !isListOfScalars(value)) {
        out += "[\n";
        for (size_t i = 0; i < value.size(); ++i) {
            out += inner;
            print(value[i], indent + 2, out);
            out += i + 1 < value.size() ? ",\n" : "\n";
        }
        out += std::string(indent, ' ') + "]";
    } else if (value.is_array()) {
        out += "[";
        for (size_t i = 0; i < value.size(); ++i) out += (i ? ", " : "") + value[i].dump();
        out += "]";
    } else {
        out += value.dump();
    }
}

}  // namespace

std::string sourceFileNameFrom(const SourceFile& file, const std::string& planDirectory) {
    fs::path name(file.name);
    if (name.is_absolute()) return file.name;
    fs::path planFolder =
        fs::weakly_canonical(planDirectory.empty() ? fs::current_path() : fs::absolute(planDirectory));
    if (planFolder == fs::weakly_canonical(file.directory)) return file.name;
    fs::path full = fs::path(file.directory) / name;
    if (full.filename().empty()) full = full.parent_path();  // a folder written with a trailing slash
    fs::path last = full.filename();
    fs::path resolved = last == "." || last == ".." ? fs::weakly_canonical(full)
                                                    : fs::weakly_canonical(full.parent_path()) / last;
    fs::path relative = resolved.lexically_relative(planFolder);
    return relative.empty() ? resolved.string() : relative.string();
}

std::string planText(const Scene& scene, const std::string& planDirectory, const std::string& label) {
    Json volumes = Json::array(), meshes = Json::array();
    for (size_t i = 0; i < scene.volumes.size(); ++i)
        volumes.push_back(volumeJson(scene.volumes[i], i, planDirectory, label));
    for (const Mesh& mesh : scene.meshes) meshes.push_back(meshJson(mesh, planDirectory));
    Json root{{"volumes", volumes},
              {"meshes", meshes},
              {"camera", Json(cameraJson(scene.camera))},
              {"background", vectorJson(scene.background)},
              {"render", Json(renderSettingsJson(scene.render))}};
    writePlanningSetups(scene, root);
    writePlanObjects(scene, root);
    std::string text;
    print(root, 0, text);
    return text + "\n";
}

void savePlanFile(const Scene& scene, const std::string& path) {
    std::string folder = fs::absolute(path).parent_path().string();
    writeWholeFile(path, planText(scene, folder, path), "plan");
}

}  // namespace dovetail
