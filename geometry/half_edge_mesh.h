#pragma once
// Triangle soups (three positions per triangle, as scene meshes and files
// hold them) as OpenMesh half-edge meshes, and the checks an implant's
// surface must pass before a volume or a cross-section of it means anything:
// closed (no boundary), manifold, consistently oriented.
#include <cstddef>
#include <vector>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <glm/glm.hpp>

namespace dovetail {

struct HalfEdgeTraits : OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;  // the scene's double precision
};
using HalfEdgeMesh = OpenMesh::TriMesh_ArrayKernelT<HalfEdgeTraits>;

struct WeldedMesh {
    HalfEdgeMesh mesh;
    // Per input triangle: its face, or an invalid handle where it was left out.
    std::vector<OpenMesh::FaceHandle> faceOfTriangle;
    size_t degenerateTriangles = 0;  // two or three corners at one position
    // Triangles OpenMesh could not link: a third face on an edge, or a face
    // that runs along an edge in the same direction as its neighbour.
    size_t rejectedTriangles = 0;
};

// Corners at exactly the same position become one vertex (files and the
// procedural meshes repeat shared corners bit for bit).
WeldedMesh weldTriangles(const std::vector<glm::dvec3>& positions);

struct SurfaceCheck {
    size_t vertices = 0, triangles = 0;
    size_t degenerateTriangles = 0;
    size_t boundaryEdges = 0;         // edges with one triangle
    size_t boundaryLoops = 0;         // closed chains of boundary edges (holes) of the linked triangles
    // Triangles OpenMesh could not link (WeldedMesh::rejectedTriangles): each
    // leaves a hole in the half-edge mesh the cross-sections walk.
    size_t unlinkedTriangles = 0;
    size_t nonManifoldEdges = 0;      // edges with three triangles or more
    size_t nonManifoldVertices = 0;   // vertices whose triangles form more than one fan (two cones tip to tip)
    size_t inconsistentEdges = 0;     // two triangles running along the edge in one direction
    double enclosedVolume = 0.0;      // divergence theorem: positive for outward faces
    double area = 0.0;

    bool watertight() const { return boundaryEdges == 0; }
    bool manifold() const { return nonManifoldEdges == 0 && nonManifoldVertices == 0; }
    bool consistentlyOriented() const { return inconsistentEdges == 0; }
    // A solid: its enclosed volume is meaningful and positive.
    bool closedSurface() const {
        return watertight() && manifold() && consistentlyOriented() && enclosedVolume > 0.0;
    }
};

SurfaceCheck checkSurface(const std::vector<glm::dvec3>& positions);

}  // namespace dovetail
