#include "geometry/mesh_cross_section.h"

#include <algorithm>

#include "geometry/half_edge_mesh.h"

namespace dovetail {
namespace {

using Halfedge = HalfEdgeMesh::HalfedgeHandle;

struct Cutter {
    const HalfEdgeMesh& mesh;
    std::vector<double> side;  // signed distance (scaled) per vertex
    std::vector<bool> used;    // per edge: its crossing point is in a polyline

    bool positive(OpenMesh::VertexHandle v) const { return side[v.idx()] >= 0.0; }
    // The edge runs from the negative side to the positive one (or back).
    bool crosses(Halfedge h) const {
        return positive(mesh.from_vertex_handle(h)) != positive(mesh.to_vertex_handle(h));
    }
    bool upward(Halfedge h) const { return !positive(mesh.from_vertex_handle(h)); }
    glm::dvec3 crossing(Halfedge h) const {
        OpenMesh::VertexHandle a = mesh.from_vertex_handle(h), b = mesh.to_vertex_handle(h);
        const OpenMesh::Vec3d& pa = mesh.point(a);
        const OpenMesh::Vec3d& pb = mesh.point(b);
        double sa = side[a.idx()], sb = side[b.idx()];
        // A vertex on the plane (side 0) is the crossing itself: t is 0 or 1 exactly.
        double t = sa / (sa - sb);
        OpenMesh::Vec3d p = pa + t * (pb - pa);
        if (sa == 0.0) p = pa;
        if (sb == 0.0) p = pb;
        return {p[0], p[1], p[2]};
    }
    // In the face of `h`, the other crossed half-edge.
    Halfedge otherCrossing(Halfedge h) const {
        for (Halfedge g = mesh.next_halfedge_handle(h); g != h; g = mesh.next_halfedge_handle(g))
            if (crosses(g)) return g;
        return h;  // unreachable: a triangle crossed once is crossed twice
    }
};

void appendPoint(std::vector<glm::dvec3>& points, const glm::dvec3& p) {
    if (points.empty() || points.back() != p) points.push_back(p);
}

// Walks from the crossed half-edge `start` (its face holds the first segment):
// within each face from the edge going up across the plane to the edge going
// down, then into the neighbour across that edge, until the walk returns to
// `start` or leaves the mesh through a hole.
CrossSectionLoop walk(Cutter& cutter, Halfedge start) {
    const HalfEdgeMesh& mesh = cutter.mesh;
    CrossSectionLoop loop;
    Halfedge h = start;
    while (true) {
        cutter.used[mesh.edge_handle(h).idx()] = true;
        appendPoint(loop.points, cutter.crossing(h));
        Halfedge out = cutter.otherCrossing(h);
        cutter.used[mesh.edge_handle(out).idx()] = true;
        Halfedge across = mesh.opposite_halfedge_handle(out);
        if (mesh.is_boundary(across)) {
            appendPoint(loop.points, cutter.crossing(out));
            break;
        }
        if (across == start) {
            loop.closed = true;
            break;
        }
        h = across;
    }
    if (loop.closed && loop.points.size() > 1 && loop.points.front() == loop.points.back()) loop.points.pop_back();
    return loop;
}

}  // namespace

std::vector<CrossSectionLoop> crossSection(const std::vector<glm::dvec3>& positions, const CutPlane& plane) {
    WeldedMesh welded = weldTriangles(positions);
    const HalfEdgeMesh& mesh = welded.mesh;
    Cutter cutter{mesh, std::vector<double>(mesh.n_vertices()), std::vector<bool>(mesh.n_edges(), false)};
    for (HalfEdgeMesh::VertexHandle v : mesh.vertices()) {
        const OpenMesh::Vec3d& p = mesh.point(v);
        cutter.side[v.idx()] = glm::dot(glm::dvec3(p[0], p[1], p[2]) - plane.point, plane.normal);
    }
    std::vector<CrossSectionLoop> loops;
    // Open polylines first, each from the hole where it starts: a half-edge
    // going up across the plane whose opposite lies on a hole.
    for (Halfedge h : mesh.halfedges()) {
        if (mesh.is_boundary(h) || !cutter.crosses(h) || !cutter.upward(h) || cutter.used[mesh.edge_handle(h).idx()])
            continue;
        if (mesh.is_boundary(mesh.opposite_halfedge_handle(h))) loops.push_back(walk(cutter, h));
    }
    for (Halfedge h : mesh.halfedges()) {
        if (mesh.is_boundary(h) || !cutter.crosses(h) || !cutter.upward(h) || cutter.used[mesh.edge_handle(h).idx()])
            continue;
        loops.push_back(walk(cutter, h));
    }
    // The walk goes clockwise around the solid seen from +normal (entering
    // each outward face on its upward edge): reversed to counter-clockwise.
    for (CrossSectionLoop& loop : loops) std::reverse(loop.points.begin(), loop.points.end());
    return loops;
}

}  // namespace dovetail
