#include "io/mesh_file.h"

#include <cmath>
#include <filesystem>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "io/input_error.h"
#include "io/gltf_file.h"
#include "io/stl_file.h"

namespace dovetail {
namespace {
struct DoubleTraits : public OpenMesh::DefaultTraits {
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
};
using TriangleMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;
}  // namespace

Mesh readMeshFile(const std::string& path, double unitScale) {
    if (!std::filesystem::is_regular_file(path)) throw InputError(path, "", "no such mesh file");
    std::string extension = std::filesystem::path(path).extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (extension == ".gltf" || extension == ".glb") return readGltfFile(path, unitScale);
    if (extension != ".stl" && extension != ".obj" && extension != ".ply" && extension != ".off")
        throw InputError(path, "", "unsupported mesh format '" + extension +
                                       "' (expected .stl, .obj, .ply, .off, .gltf or .glb)");
    if (extension == ".stl") return readStlFile(path, unitScale);
    TriangleMesh source;
    OpenMesh::IO::Options options;
    if (!OpenMesh::IO::read_mesh(source, path, options))
        throw InputError(path, "", "cannot read the mesh (truncated or not a " + extension + " file)");
    if (source.n_faces() == 0) throw InputError(path, "", "the mesh has no triangles");
    Mesh mesh;
    mesh.name = std::filesystem::path(path).stem().string();
    size_t triangle = 0;
    for (auto face : source.faces()) {
        for (auto vertex : source.fv_range(face)) {
            OpenMesh::Vec3d p = source.point(vertex);
            if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
                throw InputError(path, "triangle " + std::to_string(triangle), "non-finite vertex");
            mesh.positions.emplace_back(p[0] * unitScale, p[1] * unitScale, p[2] * unitScale);
        }
        ++triangle;
    }
    computeSmoothNormals(mesh);
    return mesh;
}

}  // namespace dovetail
