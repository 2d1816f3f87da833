#pragma once
// Where a plane cuts a triangle mesh: the outline as polylines, found by
// walking the half-edges of the triangles the plane crosses (each crossed
// triangle holds one segment; neighbours share its ends).
#include <vector>

#include <glm/glm.hpp>

namespace dovetail {

struct CutPlane {
    glm::dvec3 point{0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0};  // need not be unit
};

struct CrossSectionLoop {
    // Closed loops do not repeat their first point at the end. Around the
    // solid of an outward-facing closed mesh a loop runs counter-clockwise
    // seen from the normal's side (its holes clockwise).
    std::vector<glm::dvec3> points;
    bool closed = false;  // false: the walk reached a hole in the mesh at both ends
};

// Three positions per triangle, in the frame the plane is given in. A vertex
// exactly on the plane counts as on its positive side (as if the plane lay an
// infinitesimal step toward -normal), so every crossed triangle has exactly
// two crossed edges and a mesh cut through its vertices still gives closed
// loops; triangles lying in the plane add nothing. Points repeated where the
// cut passes through a vertex are merged.
std::vector<CrossSectionLoop> crossSection(const std::vector<glm::dvec3>& positions, const CutPlane& plane);

}  // namespace dovetail
