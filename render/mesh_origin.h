#pragma once
// Where a mesh's vertices are measured from when they become floats for the
// GPU: the centre of their box in the mesh's frame. Vertices written far from
// the origin (STL in patient coordinates, 1e5 to 1e7 mm, where a float holds
// 1e7 only to 1 mm) keep their digits relative to it; the shift is folded
// into the mesh's matrix in double, so the far and the placed mesh render alike.
#include <glm/glm.hpp>

#include "scene/mesh.h"

namespace dovetail {

glm::dvec3 meshOrigin(const Mesh& mesh);
// The world placement of the vertices as stored (relative to `origin`):
// mesh.transform * translate(origin).
glm::dmat4 worldFromStored(const Mesh& mesh, const glm::dvec3& origin);

}  // namespace dovetail
