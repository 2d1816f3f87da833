#include <cstring>

#include <gtest/gtest.h>

#include "scene/procedural.h"

using namespace dovetail;

TEST(Volume, BoundsReachHalfAVoxelBeyondTheCentres) {
    Volume v;
    ProceduralVolume d;
    d.dims = {4, 5, 6};
    d.spacing = {2.0, 1.0, 0.5};
    generateVolume(d, v);
    auto corners = v.worldCorners();
    EXPECT_NEAR(corners[0].x, 0.0, 1e-12);
    EXPECT_NEAR(corners[7].x, 8.0, 1e-12);
    EXPECT_NEAR(corners[7].y, 5.0, 1e-12);
    EXPECT_NEAR(corners[7].z, 3.0, 1e-12);
}

TEST(Volume, TrilinearInsideEmptyOutside) {
    Volume v;
    v.dims = {2, 1, 1};
    v.voxels.allocate(ScalarType::Float32, 2);
    v.voxels.set(0, 0.0f);
    v.voxels.set(1, 10.0f);
    bool inside = false;
    EXPECT_NEAR(v.sampleIndex({0.25, 0, 0}, inside), 2.5, 1e-12);
    EXPECT_TRUE(inside);
    EXPECT_NEAR(v.sampleIndex({-0.4, 0, 0}, inside), 0.0, 1e-12);  // clamped at the edge
    EXPECT_TRUE(inside);
    v.sampleIndex({1.6, 0, 0}, inside);
    EXPECT_FALSE(inside);
}

TEST(ProceduralVolume, SphereHoldsValueOnlyInside) {
    Volume v;
    ProceduralVolume d;
    d.shape = VolumeShape::Sphere;
    d.dims = {9, 9, 9};
    d.value = 3.0;
    generateVolume(d, v);
    EXPECT_EQ(v.voxel(4, 4, 4), 3.0);
    EXPECT_EQ(v.voxel(0, 0, 0), 0.0);
}

TEST(ProceduralVolume, NoiseIsDeterministicFromTheSeed) {
    Volume a, b, c;
    ProceduralVolume d;
    d.shape = VolumeShape::Noise;
    d.dims = {8, 8, 8};
    d.seed = 7;
    generateVolume(d, a);
    generateVolume(d, b);
    d.seed = 8;
    generateVolume(d, c);
    ASSERT_EQ(a.voxels.byteCount(), b.voxels.byteCount());
    EXPECT_EQ(std::memcmp(a.voxels.bytes(), b.voxels.bytes(), a.voxels.byteCount()), 0);
    EXPECT_NE(std::memcmp(a.voxels.bytes(), c.voxels.bytes(), a.voxels.byteCount()), 0);
}
