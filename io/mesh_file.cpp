#include "io/mesh_file.h"

#include <filesystem>

#include "io/file_names.h"
#include "io/gltf_file.h"
#include "io/input_error.h"
#include "io/stl_file.h"

namespace dovetail {

Mesh readPolygonFile(const std::string& path, const std::string& extension);  // text_mesh_files.cpp

bool isMeshFileName(const std::string& path) {
    std::string e = lowerCaseExtension(path);
    return e == ".stl" || e == ".obj" || e == ".ply" || e == ".off" || e == ".gltf" || e == ".glb";
}

double defaultUnitScale(const std::string& path) {
    std::string extension = lowerCaseExtension(path);
    return extension == ".gltf" || extension == ".glb" ? 1000.0 : 1.0;
}

Mesh readMeshFile(const std::string& path, double unitScale) {
    if (!std::filesystem::is_regular_file(path)) throw InputError(path, "", "no such mesh file");
    std::string extension = lowerCaseExtension(path);
    if (extension == ".gltf" || extension == ".glb") return readGltfFile(path, unitScale);
    if (extension == ".stl") return readStlFile(path, unitScale);
    if (extension != ".obj" && extension != ".ply" && extension != ".off")
        throw InputError(path, "", "unsupported mesh format '" + extension +
                                       "' (expected .stl, .obj, .ply, .off, .gltf or .glb)");
    Mesh mesh = readPolygonFile(path, extension);
    mesh.name = std::filesystem::path(path).stem().string();
    for (glm::dvec3& p : mesh.positions) p *= unitScale;
    computeSmoothNormals(mesh);
    return mesh;
}

}  // namespace dovetail
