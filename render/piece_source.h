#pragma once
// Where a split piece (bsp_forest.h) came from: its source triangle within
// its mesh and each corner's barycentric weights in that triangle, so the
// per-vertex values of a mesh (its band values, scene/vertex_bands.h) carry
// over to the piece exactly as the GPU would interpolate them across the source.
#include <cstdint>

#include <glm/glm.hpp>

namespace dovetail {

struct PieceSource {
    uint32_t triangle = 0;  // within its mesh
    glm::vec3 weights[3] = {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)};
};

}  // namespace dovetail
