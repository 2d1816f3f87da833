#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "render/slab_buckets.h"

using namespace dovetail;

namespace {

// The definition, checked bucket by bucket: a triangle belongs to every bucket
// whose half-open range meets its widened depth range.
std::vector<std::vector<uint32_t>> bruteForce(const SlabLayout& layout, const std::vector<float>& depths,
                                              double tolerance) {
    std::vector<std::vector<uint32_t>> buckets(layout.bucketCount());
    for (uint32_t t = 0; t < depths.size() / 3; ++t) {
        double low = std::min({depths[3 * t], depths[3 * t + 1], depths[3 * t + 2]}) - tolerance;
        double high = std::max({depths[3 * t], depths[3 * t + 1], depths[3 * t + 2]}) + tolerance;
        for (int b = 0; b < layout.bucketCount(); ++b) {
            double bucketLow, bucketHigh;
            layout.bucketRange(b, bucketLow, bucketHigh);
            if (high >= bucketLow && low < bucketHigh) buckets[b].push_back(t);
        }
    }
    return buckets;
}

void expectSameAsBruteForce(const SlabLayout& layout, const std::vector<float>& depths, double tolerance) {
    SlabBuckets buckets;
    buckets.build(layout, depths, {}, tolerance);
    auto expected = bruteForce(layout, depths, tolerance);
    ASSERT_EQ(buckets.bucketCount(), layout.bucketCount());
    size_t total = 0;
    for (int b = 0; b < layout.bucketCount(); ++b) {
        std::vector<uint32_t> got(buckets.entries().begin() + buckets.bucketBegin(b),
                                  buckets.entries().begin() + buckets.bucketBegin(b) + buckets.bucketSize(b));
        ASSERT_EQ(got, expected[b]) << "bucket " << b;  // same members, storage order
        total += got.size();
    }
    EXPECT_EQ(buckets.totalEntries(), total);
}

// Slices at depths exactly representable in float: back 64, spacing 1.
SlabLayout exactLayout() {
    SlabLayout layout;
    layout.rebuild(0.0, 64.0, 64);
    return layout;
}

}  // namespace

TEST(SlabBuckets, MatchBruteForceOnRandomTriangles) {
    SlabLayout layout = exactLayout();
    std::mt19937 random(11);
    std::uniform_real_distribution<float> depth(-10.0f, 74.0f), size(0.0f, 6.0f);
    std::vector<float> depths;
    for (int t = 0; t < 5000; ++t) {
        float base = depth(random), extent = size(random);
        for (int c = 0; c < 3; ++c) depths.push_back(base + extent * std::uniform_real_distribution<float>(0, 1)(random));
    }
    expectSameAsBruteForce(layout, depths, 0.0);
    expectSameAsBruteForce(layout, depths, 1e-3);
}

TEST(SlabBuckets, VerticesExactlyOnSlicePlanes) {
    SlabLayout layout = exactLayout();
    std::vector<float> depths;
    for (int k = 0; k + 3 < layout.sliceCount; ++k) {
        float a = static_cast<float>(layout.sliceDepth(k)), b = static_cast<float>(layout.sliceDepth(k + 3));
        depths.insert(depths.end(), {a, b, a});
        depths.insert(depths.end(), {a, a, b});
    }
    expectSameAsBruteForce(layout, depths, 0.0);
}

TEST(SlabBuckets, TriangleCoplanarWithASliceGoesIntoOneBucket) {
    SlabLayout layout = exactLayout();
    float plane = static_cast<float>(layout.sliceDepth(10));
    std::vector<float> depths = {plane, plane, plane};
    SlabBuckets buckets;
    buckets.build(layout, depths, {}, 0.0);
    EXPECT_EQ(buckets.totalEntries(), 1u);
    EXPECT_EQ(buckets.bucketSize(layout.bucketOf(plane)), 1u);
    expectSameAsBruteForce(layout, depths, 0.0);
}

TEST(SlabBuckets, ZeroAreaTrianglesAreBucketedByTheirDepthRange) {
    SlabLayout layout = exactLayout();
    std::vector<float> depths = {5.0f, 5.0f, 5.0f, 7.25f, 20.5f, 7.25f, 30.0f, 30.0f, 31.5f};
    expectSameAsBruteForce(layout, depths, 0.0);
}

TEST(SlabBuckets, TrianglesBeyondTheVolumesGoToTheOuterBuckets) {
    SlabLayout layout = exactLayout();
    std::vector<float> depths = {100.0f, 101.0f, 102.0f, -5.0f, -6.0f, -7.0f};
    SlabBuckets buckets;
    buckets.build(layout, depths, {}, 0.0);
    EXPECT_EQ(buckets.bucketSize(0), 1u);
    EXPECT_EQ(buckets.bucketSize(layout.sliceCount), 1u);
    EXPECT_EQ(buckets.totalEntries(), 2u);
}

TEST(SlabBuckets, AGivenOrderIsKeptInsideEveryBucket) {
    SlabLayout layout = exactLayout();
    std::vector<float> depths;
    for (int t = 0; t < 10; ++t) depths.insert(depths.end(), {20.0f + t * 0.1f, 22.0f, 21.0f});
    std::vector<uint32_t> order = {9, 3, 0, 7, 1, 8, 2, 6, 4, 5};
    SlabBuckets buckets;
    buckets.build(layout, depths, order, 0.0);
    for (int b = 0; b < layout.bucketCount(); ++b) {
        if (buckets.bucketSize(b) == 0) continue;
        std::vector<uint32_t> got(buckets.entries().begin() + buckets.bucketBegin(b),
                                  buckets.entries().begin() + buckets.bucketBegin(b) + buckets.bucketSize(b));
        std::vector<uint32_t> expected;
        for (uint32_t t : order)
            if (std::find(got.begin(), got.end(), t) != got.end()) expected.push_back(t);
        EXPECT_EQ(got, expected);
    }
}

TEST(SlabBuckets, SteadyStateRebuildKeepsItsStorage) {
    SlabLayout layout = exactLayout();
    std::vector<float> depths(3 * 1000, 30.0f);
    SlabBuckets buckets;
    buckets.build(layout, depths, {}, 0.5);
    const uint32_t* storage = buckets.entries().data();
    buckets.build(layout, depths, {}, 0.5);
    EXPECT_EQ(buckets.entries().data(), storage);
}
