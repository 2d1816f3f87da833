#pragma once
// Clearance: how close a mesh's surface comes to a structure, either the
// voxels of a volume at or above a threshold (bone in a CT, vessels in an
// angiogram) or another mesh. docs/design.md "Clearance" derives the bounds.
//
// The mesh is sampled at its vertices (equal positions merged) and at its
// triangles' centroids. The distance is 1-Lipschitz, so the surface's true
// minimum is at least the samples' minimum less `samplingBound`, the largest
// distance from any point of a triangle to its nearest vertex.
#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <tuple>
#include <memory>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "geometry/distance_transform.h"
#include "geometry/triangle_bvh.h"
#include "scene/mesh.h"
#include "scene/planning_setups.h"
#include "scene/volume.h"

namespace dovetail {

enum class ClearanceBand { Red = 0, Amber = 1, Green = 2 };
ClearanceBand bandOf(double distance, const ClearanceBands& bands);

// A mesh's sample points in its own frame, computed once per mesh: its
// distinct vertices, and on each triangle its centroid or, where the
// triangle's covering radius (the largest distance from a point of it to its
// nearest vertex) exceeds `maxCoveringRadius`, the vertices and centroids of
// the pieces that halving its longest edge again and again leaves, each
// within that radius.
struct MeshSamples {
    std::vector<glm::dvec3> vertices;        // distinct positions
    std::vector<uint32_t> positionVertex;    // mesh.positions[i] is vertices[positionVertex[i]]
    std::vector<glm::dvec3> surfacePoints;   // the triangles' other samples
    std::vector<uint32_t> surfaceTriangle;   // the mesh triangle each surface point lies on
    double coveringRadius = 0.0;             // the largest over the (sub-)triangles, in the mesh's frame
    explicit MeshSamples(const Mesh& mesh,
                         double maxCoveringRadius = std::numeric_limits<double>::infinity());
};

struct ClearanceResult {
    bool found = false;  // false: the structure is empty (no voxel at the threshold, no triangle)
    double minimum = std::numeric_limits<double>::infinity();  // mm, over every sample
    glm::dvec3 meshPoint{0.0}, structurePoint{0.0};            // world, the pair at the minimum
    std::vector<double> vertexDistances;                       // per MeshSamples::vertices
    std::array<size_t, 3> bandCounts{0, 0, 0};                 // vertices per ClearanceBand
    // The surface's minimum is at least minimum - samplingBound (mm).
    double samplingBound = 0.0;
    // A volume's distances lie in [true, true + structureBound] (mm): half the
    // voxel diagonal; 0 for a mesh (exact).
    double structureBound = 0.0;
};

// The distance to a volume's threshold surface: the exact distance
// transform of its voxels >= threshold (built once), then per point the
// nearest foreground voxel centre among those of the 8 surrounding voxel
// centres, and the point where the segment to it crosses the threshold
// (trilinear values, bisection). Throws std::invalid_argument for a volume
// whose voxel axes are not orthogonal (the transform needs a box grid).
class VolumeDistanceField {
public:
    VolumeDistanceField(const Volume& volume, double threshold);

    struct Nearest {
        bool found = false;
        double distance = 0.0;      // mm; 0 where the point is inside the structure
        glm::dvec3 point{0.0};      // world: on the threshold surface (or the query point, inside)
    };
    // `volume` is the one the field was built from, with its pose now.
    Nearest nearest(const Volume& volume, const glm::dvec3& world) const;
    // The same with the volume's index-to-world matrix and its inverse given
    // (computed once for many points).
    Nearest nearest(const Volume& volume, const glm::dmat4& toWorld, const glm::dmat4& toIndex,
                    const glm::dvec3& world) const;

    bool empty() const { return empty_; }
    double threshold() const { return threshold_; }
    double halfVoxelDiagonal() const { return 0.5 * glm::length(transform_.spacing); }

private:
    bool inStructure(const Volume& volume, const glm::dvec3& index) const;

    DistanceTransform transform_;
    double threshold_ = 0.0;
    bool empty_ = true;
};

// Clearance from the mesh to a volume's structure.
ClearanceResult clearanceToVolume(const Mesh& mesh, const MeshSamples& samples, const Volume& volume,
                                  const VolumeDistanceField& field, const ClearanceBands& bands);
// Clearance from the mesh to another mesh's surface (`structureBvh` built over
// the structure's triangles in its own frame; see buildMeshBvh).
// `nearestTriangles`, when given: per distinct vertex, the structure triangle
// found nearest last time (in) and this time (out). The distance to that
// triangle bounds the search, which then visits only what lies nearer: a
// drag moves the mesh a little, so last time's triangle is nearly nearest.
ClearanceResult clearanceToMesh(const Mesh& mesh, const MeshSamples& samples, const Mesh& structure,
                                const TriangleBvh& structureBvh, const ClearanceBands& bands,
                                std::vector<uint32_t>* nearestTriangles = nullptr);
TriangleBvh buildMeshBvh(const Mesh& mesh);

// The fields and BVHs of a session: a volume's distance transform is built
// once per volume and threshold, a mesh's samples and BVH once per mesh;
// moving either keeps them (they live in the objects' own frames). `forget`
// drops what was built for an object whose voxels or triangles changed.
class ClearanceCache {
public:
    const VolumeDistanceField& field(const Volume& volume, double threshold);
    // Whether the field of a volume and threshold is built; one built
    // elsewhere (off the UI thread) handed over.
    bool hasField(ObjectId volume, double threshold) const { return fields_.count({volume, threshold}) > 0; }
    void adoptField(ObjectId volume, double threshold, std::unique_ptr<VolumeDistanceField> field) {
        fields_[{volume, threshold}] = std::move(field);
    }
    const MeshSamples& samples(const Mesh& mesh,
                               double maxCoveringRadius = std::numeric_limits<double>::infinity());
    const TriangleBvh& bvh(const Mesh& mesh);
    void forget(ObjectId id);

    ClearanceResult toVolume(const Mesh& mesh, const Volume& volume, double threshold, const ClearanceBands& bands,
                             double maxCoveringRadius = std::numeric_limits<double>::infinity());
    ClearanceResult toMesh(const Mesh& mesh, const Mesh& structure, const ClearanceBands& bands,
                           double maxCoveringRadius = std::numeric_limits<double>::infinity());

private:
    std::map<std::pair<ObjectId, double>, std::unique_ptr<VolumeDistanceField>> fields_;
    std::map<std::pair<ObjectId, double>, std::unique_ptr<MeshSamples>> samples_;
    std::map<ObjectId, std::unique_ptr<TriangleBvh>> bvhs_;
    // Per (mesh, structure, covering radius): each vertex's nearest triangle last time.
    std::map<std::tuple<ObjectId, ObjectId, double>, std::vector<uint32_t>> nearestTriangles_;
};

}  // namespace dovetail
