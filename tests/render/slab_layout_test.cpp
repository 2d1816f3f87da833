#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "render/slab_layout.h"

using namespace dovetail;

namespace {
bool inRange(const SlabLayout& layout, int bucket, double depth) {
    double low, high;
    layout.bucketRange(bucket, low, high);
    return depth >= low && depth < high;
}
}  // namespace

TEST(SlabLayout, SlicesSitAtTheMidpointsOfEqualIntervals) {
    SlabLayout layout;
    layout.rebuild(10.0, 20.0, 4);
    ASSERT_EQ(layout.sliceCount, 4);
    EXPECT_DOUBLE_EQ(layout.spacing, 2.5);
    EXPECT_DOUBLE_EQ(layout.sliceDepth(0), 18.75);
    EXPECT_DOUBLE_EQ(layout.sliceDepth(3), 11.25);
    EXPECT_EQ(layout.bucketCount(), 5);
}

// Every depth, including one exactly on a slice plane, lies in exactly one
// bucket, and bucketOf names that bucket.
TEST(SlabLayout, BucketsPartitionAllDepthsHalfOpen) {
    SlabLayout layout;
    layout.rebuild(-3.0, 97.0, 100);
    std::vector<double> depths = {-1e9, -3.0, 97.0, 1e9};
    for (int k = 0; k < layout.sliceCount; ++k) {
        depths.push_back(layout.sliceDepth(k));
        depths.push_back(std::nextafter(layout.sliceDepth(k), 1e300));
        depths.push_back(std::nextafter(layout.sliceDepth(k), -1e300));
    }
    std::mt19937 random(5);
    std::uniform_real_distribution<double> uniform(-10.0, 110.0);
    for (int i = 0; i < 1000; ++i) depths.push_back(uniform(random));
    for (double depth : depths) {
        int holders = 0;
        for (int b = 0; b < layout.bucketCount(); ++b) holders += inRange(layout, b, depth);
        ASSERT_EQ(holders, 1) << "depth " << depth;
        ASSERT_TRUE(inRange(layout, layout.bucketOf(depth), depth)) << "depth " << depth;
    }
}

TEST(SlabLayout, APointOnASlicePlaneBelongsToTheSlabInFrontOfIt) {
    SlabLayout layout;
    layout.rebuild(0.0, 8.0, 8);
    // Slice 2 at depth 5.5: the slab [5.5, 6.5) is bucket 2, drawn after slice 1
    // and before slice 2.
    EXPECT_EQ(layout.bucketOf(5.5), 2);
    EXPECT_EQ(layout.bucketOf(std::nextafter(5.5, 0.0)), 3);
}

TEST(SlabLayout, NoVolumeMeansOneBucket) {
    SlabLayout layout;
    layout.rebuild(0.0, 0.0, 100);
    EXPECT_EQ(layout.sliceCount, 0);
    EXPECT_EQ(layout.bucketCount(), 1);
    EXPECT_EQ(layout.bucketOf(42.0), 0);
}
