#pragma once
// Empty-space skipping: the volume cut into bricks of 16^3 voxels, each with
// the range of scalars its trilinear samples can take. A brick whose whole
// range maps to zero opacity is left out of the proxy geometry, so empty space
// costs no fragments.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/brick_boxes.h"
#include "scene/volume.h"

namespace dovetail {

class BrickOccupancy {
public:
    static constexpr int kBrickSize = 16;

    // Scalar ranges per brick, over its voxels and a one-voxel apron (the
    // samples near a brick face blend in the neighbour's voxels).
    void build(const Volume& volume);
    // Which bricks the transfer function leaves visible.
    void classify(const TransferFunction& function);

    // Bricks along each axis.
    const glm::ivec3& brickCounts() const { return bricks_; }
    // Marks the visible bricks in `grid` (of this occupancy's counts), keeping
    // those it marks already: the union over volumes on one grid.
    void markVisible(BrickGrid& grid) const;
    // The voxel-index box around every visible brick; false when none is.
    bool visibleBounds(const glm::ivec3& dims, glm::dvec3& low, glm::dvec3& high) const;
    // The voxel-index coordinate of brick boundary g along an axis (bounds included).
    static double gridCoordinate(int g, int brickCount, int dims) {
        return g >= brickCount ? dims - 0.5 : g * kBrickSize - 0.5;
    }

private:
    glm::ivec3 bricks_{0};
    std::vector<glm::vec2> ranges_;
    std::vector<uint32_t> occupied_;
};

}  // namespace dovetail
