#pragma once
// The point of a triangle nearest a given point: the Voronoi-region walk of
// Ericson, "Real-Time Collision Detection" (2005) section 5.1.5, in double.
#include <glm/glm.hpp>

namespace dovetail {

// The point of triangle (a, b, c) nearest `p`; degenerate triangles give a
// point of their segment or vertex.
glm::dvec3 closestPointOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// The squared distance from `p` to the box [low, high] (0 inside).
double squaredDistanceToBox(const glm::dvec3& p, const glm::dvec3& low, const glm::dvec3& high);

}  // namespace dovetail
