#pragma once
// Finer empty-space skipping (render.empty_space_skipping): the visible bricks
// of brick_occupancy.h merged into few disjoint boxes, so that each slice's
// proxy is a handful of polygons (one per box it cuts) rather than one per
// brick, which multiplied llvmpipe's triangles (docs/design.md).
#include <vector>

#include <glm/glm.hpp>

namespace dovetail {

// Bricks [low, high) along each axis, in brick indices.
struct BrickBox {
    glm::ivec3 low{0}, high{0};
    bool operator==(const BrickBox&) const = default;
};

// A grid of bricks, x fastest: 1 where a brick is occupied.
struct BrickGrid {
    glm::ivec3 counts{0};
    std::vector<unsigned char> occupied;
    size_t index(const glm::ivec3& b) const { return (static_cast<size_t>(b.z) * counts.y + b.y) * counts.x + b.x; }
};

// Disjoint boxes whose union is exactly the occupied bricks: greedy, each box
// grown from its first brick along x, then y, then z, as far as the bricks
// are occupied and not yet taken.
std::vector<BrickBox> mergeIntoBoxes(const BrickGrid& grid);

// Occupies every brick within `radius` bricks (along each axis) of an
// occupied one: the reach of a sample that reads the medium off its own point.
void dilate(BrickGrid& grid, int radius);

}  // namespace dovetail
