// The exact distance transform against brute force: for every voxel, the
// smallest distance to any foreground voxel centre, over every pair.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "geometry/distance_transform.h"

using namespace dovetail;

namespace {

double bruteForceSquaredDistance(const std::vector<uint8_t>& mask, const glm::ivec3& dims, const glm::dvec3& spacing,
                                 const glm::ivec3& voxel) {
    double best = std::numeric_limits<double>::infinity();
    size_t i = 0;
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x, ++i)
                if (mask[i]) {
                    glm::dvec3 offset = glm::dvec3(glm::ivec3(x, y, z) - voxel) * spacing;
                    best = std::min(best, glm::dot(offset, offset));
                }
    return best;
}

void expectMatchesBruteForce(const std::vector<uint8_t>& mask, const glm::ivec3& dims, const glm::dvec3& spacing) {
    DistanceTransform transform = euclideanDistanceTransform(mask, dims, spacing);
    ASSERT_EQ(transform.squaredDistance.size(), mask.size());
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x) {
                glm::ivec3 voxel(x, y, z);
                size_t i = transform.linearIndex(voxel);
                double expected = bruteForceSquaredDistance(mask, dims, spacing, voxel);
                if (std::isinf(expected)) {
                    EXPECT_EQ(transform.nearest[i], DistanceTransform::kNoVoxel);
                    EXPECT_TRUE(std::isinf(transform.squaredDistance[i]));
                    continue;
                }
                uint32_t nearest = transform.nearest[i];
                ASSERT_NE(nearest, DistanceTransform::kNoVoxel) << x << "," << y << "," << z;
                ASSERT_TRUE(mask[nearest]) << "the nearest voxel is not foreground";
                // The nearest voxel's distance, measured in double from the
                // integer offsets, is the brute-force one up to the rounding
                // of the envelope's crossings (a few ulps of d^2: 1e-12
                // relative is far above that, far below any wrong site, which
                // differs by at least min(spacing)^2 / d^2 relative).
                glm::dvec3 offset = glm::dvec3(transform.voxelOf(nearest) - voxel) * spacing;
                EXPECT_NEAR(glm::dot(offset, offset), expected, 1e-12 * expected + 1e-300)
                    << "voxel " << x << "," << y << "," << z << " spacing " << spacing.x << "," << spacing.y << ","
                    << spacing.z;
                // The stored field is that value rounded to float (half an ulp: 2^-24 relative).
                EXPECT_NEAR(transform.squaredDistance[i], expected, std::ldexp(expected, -24) * 1.0001);
            }
}

std::vector<uint8_t> randomMask(const glm::ivec3& dims, double density, uint32_t seed) {
    std::mt19937 random(seed);
    std::bernoulli_distribution foreground(density);
    std::vector<uint8_t> mask(static_cast<size_t>(dims.x) * dims.y * dims.z);
    for (uint8_t& m : mask) m = foreground(random) ? 1 : 0;
    return mask;
}

}  // namespace

TEST(DistanceTransform, RandomMasksEqualBruteForceAtSeveralSpacings) {
    const glm::dvec3 spacings[] = {{1.0, 1.0, 1.0}, {0.5, 0.5, 2.5}, {0.3, 1.7, 0.9}, {3.0, 0.25, 0.25}};
    const double densities[] = {0.002, 0.02, 0.3};
    uint32_t seed = 1;
    for (const glm::dvec3& spacing : spacings)
        for (double density : densities) {
            glm::ivec3 dims(13, 9, 11);
            expectMatchesBruteForce(randomMask(dims, density, seed++), dims, spacing);
        }
}

TEST(DistanceTransform, OneVoxelThickAndLongRowsEqualBruteForce) {
    for (glm::ivec3 dims : {glm::ivec3(1, 1, 40), glm::ivec3(40, 1, 1), glm::ivec3(1, 17, 3), glm::ivec3(6, 1, 7)})
        expectMatchesBruteForce(randomMask(dims, 0.05, 7), dims, {0.7, 1.3, 2.1});
}

TEST(DistanceTransform, EmptyMaskHasNoNearestVoxel) {
    glm::ivec3 dims(5, 4, 3);
    std::vector<uint8_t> mask(60, 0);
    DistanceTransform transform = euclideanDistanceTransform(mask, dims, {1, 2, 3});
    for (size_t i = 0; i < mask.size(); ++i) {
        EXPECT_EQ(transform.nearest[i], DistanceTransform::kNoVoxel);
        EXPECT_TRUE(std::isinf(transform.squaredDistance[i]));
    }
}

TEST(DistanceTransform, FullMaskIsZeroEverywhereAndEachVoxelItsOwnNearest) {
    glm::ivec3 dims(5, 4, 3);
    std::vector<uint8_t> mask(60, 1);
    DistanceTransform transform = euclideanDistanceTransform(mask, dims, {1, 2, 3});
    for (size_t i = 0; i < mask.size(); ++i) {
        EXPECT_EQ(transform.nearest[i], i);
        EXPECT_EQ(transform.squaredDistance[i], 0.0f);
    }
}

TEST(DistanceTransform, RefusesAMaskOfTheWrongSizeAndBadSpacing) {
    EXPECT_THROW(euclideanDistanceTransform(std::vector<uint8_t>(5), {2, 2, 2}, {1, 1, 1}), std::invalid_argument);
    EXPECT_THROW(euclideanDistanceTransform(std::vector<uint8_t>(8), {2, 2, 2}, {1, 0, 1}), std::invalid_argument);
}
