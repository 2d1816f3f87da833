#include "geometry/half_edge_mesh.h"

#include <map>
#include <utility>

#include <OpenMesh/Core/System/omstream.hh>

namespace dovetail {
namespace {

struct PositionOrder {
    bool operator()(const glm::dvec3& a, const glm::dvec3& b) const {
        if (a.x != b.x) return a.x < b.x;
        if (a.y != b.y) return a.y < b.y;
        return a.z < b.z;
    }
};

// Welded vertex indices of each triangle (-1 marks a degenerate one).
std::vector<glm::ivec3> weldedCorners(const std::vector<glm::dvec3>& positions, std::vector<glm::dvec3>& vertices) {
    std::map<glm::dvec3, int, PositionOrder> index;
    std::vector<glm::ivec3> corners;
    corners.reserve(positions.size() / 3);
    for (size_t t = 0; t + 2 < positions.size(); t += 3) {
        glm::ivec3 c;
        for (int k = 0; k < 3; ++k) {
            auto [entry, added] = index.try_emplace(positions[t + k], int(vertices.size()));
            if (added) vertices.push_back(positions[t + k]);
            c[k] = entry->second;
        }
        if (c.x == c.y || c.y == c.z || c.z == c.x) c = glm::ivec3(-1);
        corners.push_back(c);
    }
    return corners;
}

// Vertices whose triangles form more than one fan: in the link of a vertex
// (the opposite edge of each triangle around it, joined where they share a
// corner) a manifold vertex has one connected piece.
size_t countNonManifoldVertices(const std::vector<glm::ivec3>& corners, size_t vertexCount) {
    std::vector<std::vector<std::pair<int, int>>> link(vertexCount);
    for (const glm::ivec3& c : corners) {
        if (c.x < 0) continue;
        for (int k = 0; k < 3; ++k) link[c[k]].emplace_back(c[(k + 1) % 3], c[(k + 2) % 3]);
    }
    size_t count = 0;
    std::map<int, int> parent;  // union-find over the link's vertices, reused per vertex
    auto root = [&](int v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    for (const auto& edges : link) {
        parent.clear();
        for (auto [a, b] : edges) {
            parent.try_emplace(a, a);
            parent.try_emplace(b, b);
            parent[root(a)] = root(b);
        }
        int pieces = 0;
        for (const auto& [v, p] : parent) pieces += root(v) == v;
        count += pieces > 1;
    }
    return count;
}

}  // namespace

// OpenMesh prints a line on its error stream for every face it refuses (a
// damaged file would print thousands, each time a view is cut); they are
// counted in rejectedTriangles instead.
class QuietOpenMeshErrors {
public:
    QuietOpenMeshErrors() : wasEnabled_(omerr().is_enabled()) { omerr().disable(); }
    ~QuietOpenMeshErrors() {
        if (wasEnabled_) omerr().enable();
    }

private:
    bool wasEnabled_;
};

WeldedMesh weldTriangles(const std::vector<glm::dvec3>& positions) {
    QuietOpenMeshErrors quiet;
    WeldedMesh welded;
    std::vector<glm::dvec3> vertices;
    const std::vector<glm::ivec3> corners = weldedCorners(positions, vertices);
    std::vector<OpenMesh::VertexHandle> handles;
    handles.reserve(vertices.size());
    for (const glm::dvec3& v : vertices) handles.push_back(welded.mesh.add_vertex(OpenMesh::Vec3d(v.x, v.y, v.z)));
    welded.faceOfTriangle.reserve(corners.size());
    for (const glm::ivec3& c : corners) {
        if (c.x < 0) {
            ++welded.degenerateTriangles;
            welded.faceOfTriangle.emplace_back();
            continue;
        }
        // OpenMesh refuses (returns an invalid handle for) what a half-edge
        // structure cannot hold: a third face on an edge, a reversed neighbour.
        OpenMesh::FaceHandle face = welded.mesh.add_face(handles[c.x], handles[c.y], handles[c.z]);
        if (!face.is_valid()) ++welded.rejectedTriangles;
        welded.faceOfTriangle.push_back(face);
    }
    return welded;
}

SurfaceCheck checkSurface(const std::vector<glm::dvec3>& positions) {
    SurfaceCheck check;
    std::vector<glm::dvec3> vertices;
    const std::vector<glm::ivec3> corners = weldedCorners(positions, vertices);
    check.vertices = vertices.size();
    check.triangles = corners.size();
    // Each undirected edge's uses in either direction, counted from the
    // triangles themselves: OpenMesh refuses the very faces that make a
    // surface non-manifold or inconsistent, so it cannot count them.
    std::map<std::pair<int, int>, glm::ivec2> uses;  // (low, high) -> (low to high, high to low)
    for (size_t t = 0; t < corners.size(); ++t) {
        const glm::dvec3 &a = positions[3 * t], &b = positions[3 * t + 1], &c = positions[3 * t + 2];
        // Divergence theorem: the volume is the sum of the signed tetrahedra
        // from the origin to each face, a . (b x c) / 6.
        check.enclosedVolume += glm::dot(a, glm::cross(b, c)) / 6.0;
        check.area += 0.5 * glm::length(glm::cross(b - a, c - a));
        const glm::ivec3& k = corners[t];
        if (k.x < 0) {
            ++check.degenerateTriangles;
            continue;
        }
        for (int e = 0; e < 3; ++e) {
            int from = k[e], to = k[(e + 1) % 3];
            glm::ivec2& use = uses[{std::min(from, to), std::max(from, to)}];
            ++use[from < to ? 0 : 1];
        }
    }
    for (const auto& [edge, use] : uses) {
        int total = use.x + use.y;
        check.boundaryEdges += total == 1;
        check.nonManifoldEdges += total > 2;
        check.inconsistentEdges += total == 2 && use.x != 1;
    }
    check.nonManifoldVertices = countNonManifoldVertices(corners, vertices.size());
    // Holes from the half-edge structure: a boundary loop is a chain of
    // boundary half-edges, each followed by its next.
    WeldedMesh welded = weldTriangles(positions);
    check.unlinkedTriangles = welded.rejectedTriangles;
    HalfEdgeMesh& mesh = welded.mesh;
    OpenMesh::HPropHandleT<bool> seen;
    mesh.add_property(seen);
    for (HalfEdgeMesh::HalfedgeHandle h : mesh.halfedges()) mesh.property(seen, h) = false;
    for (HalfEdgeMesh::HalfedgeHandle start : mesh.halfedges()) {
        if (!mesh.is_boundary(start) || mesh.property(seen, start)) continue;
        ++check.boundaryLoops;
        HalfEdgeMesh::HalfedgeHandle h = start;
        do {
            mesh.property(seen, h) = true;
            h = mesh.next_halfedge_handle(h);
        } while (h != start && !mesh.property(seen, h));
    }
    return check;
}

}  // namespace dovetail
