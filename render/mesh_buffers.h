#pragma once
// Every mesh's triangles on the GPU in its own frame, relative to the mesh's
// origin (mesh_origin.h), as a storage buffer the polygon shader reads by
// gl_VertexID, plus float copies on the CPU for bucketing. Moving a mesh
// changes only its record, never these buffers; new triangles for one mesh
// are sent for that mesh alone (uploadChanged). A mesh coloured by bands
// (scene/vertex_bands.h) has its per-vertex values in a buffer of their own,
// sent alone when they change (setVertexBands): a drag that moves the mesh
// and recolours it sends no triangle.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "edit/change_report.h"
#include "render/gl_functions.h"
#include "render/piece_source.h"
#include "scene/mesh.h"
#include "scene/vertex_bands.h"

namespace dovetail {

// Matches MeshRecord in polygon.vert (std430).
struct MeshRecord {
    glm::mat4 eyeFromMesh;  // from the stored positions (relative to the mesh's origin)
    glm::mat4 normalFromMesh;
    glm::vec4 color;
    glm::vec4 options;  // x: lit
    glm::vec4 bandLimits;  // x: red below, y: amber below, z: 1 when coloured by bands
    glm::vec4 bandRed, bandAmber, bandGreen;
};

class MeshBuffers {
public:
    MeshBuffers();
    ~MeshBuffers();
    MeshBuffers(const MeshBuffers&) = delete;
    MeshBuffers& operator=(const MeshBuffers&) = delete;

    // Every mesh's triangles, and no extra ones.
    void upload(const std::vector<Mesh>& meshes);
    // After `changes` to the meshes given to upload (the same meshes, in the
    // same order): each mesh with a Geometry change sends its own triangles,
    // in place when their count stayed, else the meshes after it move on the
    // GPU (copied, not sent again). The extra triangles are dropped (they were
    // cut from the old ones). Returns whether any mesh changed.
    bool uploadChanged(const std::vector<Mesh>& meshes, const ChangeReport& changes);
    void uploadMesh(const std::vector<Mesh>& meshes, size_t index);
    // Triangles appended after every mesh's (split pieces from the BSP tree),
    // each in its source mesh's frame relative to its origin: positions,
    // normals, mesh index and, when given, each one's source triangle (its
    // band values are then interpolated from the source's; without, it has none).
    void setExtraTriangles(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                           const std::vector<uint32_t>& meshIndex, const std::vector<PieceSource>& sources = {});
    uint32_t baseTriangleCount() const { return baseTriangles_; }
    // A triangle's mesh, and the normal at one of its corners.
    uint32_t meshOf(uint32_t triangle) const { return static_cast<uint32_t>(baseVertices_[6 * triangle].w); }
    glm::vec3 normal(uint32_t triangle, int corner) const { return glm::vec3(baseVertices_[6 * triangle + 2 * corner + 1]); }
    // The meshes coloured by bands, by id (the others keep their colour):
    // only the values that differ from those sent are sent. Values for a
    // mesh's positions, one each (std::invalid_argument otherwise). A mesh
    // whose triangles are sent again loses its bands until they are set again.
    void setVertexBands(const std::vector<Mesh>& meshes, const MeshVertexBands& bands);
    // The bands of a mesh (by index), nullptr when it has none.
    const VertexBands* bandsOf(size_t mesh) const {
        return mesh < bands_.size() && !bands_[mesh].values.empty() ? &bands_[mesh] : nullptr;
    }
    // Values sent to the GPU since construction.
    uint64_t valuesUploaded() const { return valuesUploaded_; }
    // Per frame: the meshes' placement and colour, and the bucket entries.
    void uploadRecords(const std::vector<MeshRecord>& records);
    void uploadEntries(const std::vector<uint32_t>& entries);
    void bind() const;

    size_t meshCount() const { return firstTriangle_.size(); }
    uint32_t firstTriangle(size_t mesh) const { return firstTriangle_[mesh]; }
    uint32_t triangleCount(size_t mesh) const { return triangleCount_[mesh]; }
    // What the stored positions of a mesh are relative to, in its frame.
    const glm::dvec3& origin(size_t mesh) const { return origins_[mesh]; }
    // Positions relative to their mesh's origin, three per triangle, as the GPU has them.
    const std::vector<glm::vec3>& positions() const { return positions_; }
    // Triangles sent from the CPU to the vertex buffer since construction
    // (the meshes' and the extra ones): what an edit cost in uploads.
    uint64_t trianglesUploaded() const { return trianglesUploaded_; }

private:
    GLuint vertexBuffer_ = 0, entryBuffer_ = 0, recordBuffer_ = 0, valueBuffer_ = 0;
    size_t entryCapacity_ = 0, recordCapacity_ = 0;
    size_t vertexCapacity_ = 0;  // bytes
    std::vector<uint32_t> firstTriangle_, triangleCount_;
    std::vector<glm::dvec3> origins_;
    std::vector<glm::vec3> positions_;
    // Per vertex, as Vertex in polygon.vert (std430): position (w: mesh index), normal.
    std::vector<glm::vec4> baseVertices_;
    uint32_t baseTriangles_ = 0;
    uint64_t trianglesUploaded_ = 0;
    // Band values: per mesh as set, and per vertex as the GPU has them (0
    // where a mesh has none): the base's, then the extra triangles', each
    // interpolated from its source triangle's by its weights.
    std::vector<VertexBands> bands_;
    std::vector<float> values_;
    std::vector<uint32_t> extraMeshes_;
    std::vector<PieceSource> extraSources_;
    uint64_t valuesUploaded_ = 0;
    void resendValues();
    void fillExtraValues();
    void growVertexBuffer(size_t bytes, size_t keptBytes);
    void sendVertices(size_t firstTriangle, size_t triangles);
};

}  // namespace dovetail
