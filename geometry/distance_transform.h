#pragma once
// The exact Euclidean distance transform of a 3D mask with anisotropic
// spacing (Felzenszwalb and Huttenlocher, "Distance Transforms of Sampled
// Functions", Theory of Computing 2012): one pass per axis, each the lower
// envelope of the parabolas (s * (x - q))^2 + f(q) over a row's sites q. Each
// voxel also gets the index of a nearest foreground voxel, so the nearest
// point can be shown and distances measured exactly in double from it.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace dovetail {

struct DistanceTransform {
    static constexpr uint32_t kNoVoxel = 0xffffffffu;

    glm::ivec3 dims{0};
    glm::dvec3 spacing{1.0};
    // x fastest, then y, then z, like Volume::voxels.
    std::vector<float> squaredDistance;  // mm^2 to the nearest foreground voxel centre; +inf without one
    std::vector<uint32_t> nearest;       // linear index of a nearest foreground voxel; kNoVoxel without one

    size_t linearIndex(const glm::ivec3& voxel) const {
        return (static_cast<size_t>(voxel.z) * dims.y + voxel.y) * dims.x + voxel.x;
    }
    glm::ivec3 voxelOf(uint32_t index) const {
        return {static_cast<int>(index % dims.x), static_cast<int>(index / dims.x % dims.y),
                static_cast<int>(index / dims.x / dims.y)};
    }
};

// `mask` holds one byte per voxel (non-zero: foreground), x fastest. Throws
// std::invalid_argument for a mask of the wrong size, a spacing not positive
// or a grid of 2^32 - 1 voxels or more (indices are 32-bit).
DistanceTransform euclideanDistanceTransform(const std::vector<uint8_t>& mask, const glm::ivec3& dims,
                                             const glm::dvec3& spacing);

}  // namespace dovetail
