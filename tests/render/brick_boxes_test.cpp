// The visible bricks merged into boxes (render/brick_boxes.h): disjoint, and
// their union exactly the occupied bricks, so the slices cut from them cover
// each occupied point once and no empty brick.
#include <random>

#include <gtest/gtest.h>

#include "render/brick_boxes.h"

using namespace dovetail;

namespace {

BrickGrid randomGrid(glm::ivec3 counts, double occupiedShare, unsigned seed) {
    BrickGrid grid;
    grid.counts = counts;
    std::mt19937 random(seed);
    std::bernoulli_distribution occupied(occupiedShare);
    grid.occupied.resize(static_cast<size_t>(counts.x) * counts.y * counts.z);
    for (auto& cell : grid.occupied) cell = occupied(random) ? 1 : 0;
    return grid;
}

// How many boxes hold each brick.
std::vector<int> coverCounts(const BrickGrid& grid, const std::vector<BrickBox>& boxes) {
    std::vector<int> counts(grid.occupied.size(), 0);
    for (const BrickBox& box : boxes)
        for (int z = box.low.z; z < box.high.z; ++z)
            for (int y = box.low.y; y < box.high.y; ++y)
                for (int x = box.low.x; x < box.high.x; ++x) ++counts[grid.index({x, y, z})];
    return counts;
}

}  // namespace

TEST(BrickBoxes, CoverEveryOccupiedBrickOnceAndNoEmptyOne) {
    for (double share : {0.1, 0.5, 0.9})
        for (unsigned seed = 1; seed <= 5; ++seed) {
            BrickGrid grid = randomGrid({7, 5, 9}, share, seed);
            std::vector<BrickBox> boxes = mergeIntoBoxes(grid);
            std::vector<int> counts = coverCounts(grid, boxes);
            for (size_t i = 0; i < counts.size(); ++i)
                ASSERT_EQ(counts[i], grid.occupied[i] ? 1 : 0) << "brick " << i << ", share " << share << ", seed " << seed;
            for (const BrickBox& box : boxes) {
                EXPECT_TRUE(glm::all(glm::lessThan(box.low, box.high)));
                EXPECT_TRUE(glm::all(glm::lessThanEqual(box.high, grid.counts)));
            }
        }
}

TEST(BrickBoxes, ABlockOfBricksIsOneBox) {
    BrickGrid grid;
    grid.counts = {6, 5, 4};
    grid.occupied.assign(6 * 5 * 4, 0);
    for (int z = 1; z < 3; ++z)
        for (int y = 2; y < 5; ++y)
            for (int x = 0; x < 4; ++x) grid.occupied[grid.index({x, y, z})] = 1;
    std::vector<BrickBox> boxes = mergeIntoBoxes(grid);
    ASSERT_EQ(boxes.size(), 1u);
    EXPECT_EQ(boxes[0], (BrickBox{{0, 2, 1}, {4, 5, 3}}));
}

// A full grid but one inner brick: the boxes go around the hole.
TEST(BrickBoxes, GoAroundAHole) {
    BrickGrid grid;
    grid.counts = {4, 4, 4};
    grid.occupied.assign(64, 1);
    grid.occupied[grid.index({1, 2, 1})] = 0;
    std::vector<BrickBox> boxes = mergeIntoBoxes(grid);
    std::vector<int> counts = coverCounts(grid, boxes);
    for (size_t i = 0; i < counts.size(); ++i) EXPECT_EQ(counts[i], grid.occupied[i]);
    EXPECT_LE(boxes.size(), 6u);  // greedy: at most one box per side of the hole's brick
}

// Dilation by r occupies the bricks within r along every axis (a cube of
// side 2r + 1 around each), clipped at the grid.
TEST(BrickBoxes, DilationReachesRBricksAlongEachAxis) {
    BrickGrid grid;
    grid.counts = {9, 8, 7};
    grid.occupied.assign(9 * 8 * 7, 0);
    const glm::ivec3 seedA(4, 4, 3), seedB(0, 7, 6);
    grid.occupied[grid.index(seedA)] = grid.occupied[grid.index(seedB)] = 1;
    dilate(grid, 2);
    for (int z = 0; z < 7; ++z)
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 9; ++x) {
                glm::ivec3 b(x, y, z);
                auto near = [&](glm::ivec3 s) { return glm::all(glm::lessThanEqual(glm::abs(b - s), glm::ivec3(2))); };
                EXPECT_EQ(grid.occupied[grid.index(b)] != 0, near(seedA) || near(seedB)) << x << " " << y << " " << z;
            }
}
