// The interactive quality: what it picks for a frame cost that grows with
// slices x pixels, as a slab frame's does on llvmpipe.
#include <gtest/gtest.h>

#include "ui/interactive_quality.h"

namespace dovetail {
namespace {

// A made-up renderer: `perSlice` ms per slice at full resolution, per sample.
double frameMs(const Quality& quality, double perSlice) {
    return perSlice * quality.slices * quality.resolutionScale * quality.resolutionScale * quality.msaa;
}

TEST(InteractiveQuality, IdleIsFullQuality) {
    InteractiveQuality quality(60.0);
    EXPECT_EQ(quality.choose(false, 320, 4), (Quality{true, 320, 4, 1.0}));
    quality.record({true, 320, 4, 1.0}, 6500.0);
    EXPECT_EQ(quality.choose(false, 320, 4), (Quality{true, 320, 4, 1.0}));
}

TEST(InteractiveQuality, FewerSlicesMeetTheTargetAfterOneFullFrame) {
    InteractiveQuality quality(60.0);
    const double perSlice = 0.5;  // 320 slices, 4 samples: 640 ms
    Quality full{true, 320, 4, 1.0};
    quality.record(full, frameMs(full, perSlice));
    Quality dragging = quality.choose(true, 320, 4);
    EXPECT_FALSE(dragging.full);
    EXPECT_EQ(dragging.msaa, 1);
    EXPECT_EQ(dragging.resolutionScale, 1.0);
    EXPECT_EQ(dragging.slices, 120);  // 60 ms / 0.5 ms
    EXPECT_LE(frameMs(dragging, perSlice), 60.0);
    // Never more than the plan's slices.
    EXPECT_EQ(quality.choose(true, 64, 4).slices, 64);
}

TEST(InteractiveQuality, BelowTheFewestSlicesTheResolutionDrops) {
    InteractiveQuality quality(60.0);
    const double perSlice = 10.0;  // even 24 slices take 240 ms at full size
    Quality full{true, 320, 1, 1.0};
    quality.record(full, frameMs(full, perSlice));
    Quality dragging = quality.choose(true, 320, 1);
    EXPECT_EQ(dragging.slices, InteractiveQuality::minimumSlices);
    EXPECT_NEAR(dragging.resolutionScale, 0.5, 1e-12);  // 240 ms x scale^2 = 60 ms
    EXPECT_NEAR(frameMs(dragging, perSlice), 60.0, 1e-9);
}

TEST(InteractiveQuality, AtTheLowestResolutionSlicesDropAgain) {
    InteractiveQuality quality(60.0);
    // 100 ms a slice at full size: 24 slices would need a scale of 0.16, below the lowest.
    Quality seen{false, 24, 1, InteractiveQuality::lowestScale};
    quality.record(seen, frameMs(seen, 100.0));
    Quality next = quality.choose(true, 320, 1);
    EXPECT_EQ(next.resolutionScale, InteractiveQuality::lowestScale);
    EXPECT_EQ(next.slices, 9);  // 60 ms / (100 ms x 0.25^2) = 9.6
    EXPECT_LE(frameMs(next, 100.0), 60.0);
    // Dearer still: never fewer than the floor.
    InteractiveQuality dear(60.0);
    dear.record(seen, frameMs(seen, 1000.0));
    EXPECT_EQ(dear.choose(true, 320, 1).slices, InteractiveQuality::fewestSlices);
}

TEST(InteractiveQuality, FollowsAChangeOfCost) {
    InteractiveQuality quality(60.0);
    Quality first{false, 24, 1, 1.0};
    quality.record(first, frameMs(first, 0.5));
    for (int frame = 0; frame < 12; ++frame) {
        Quality next = quality.choose(true, 1024, 1);
        quality.record(next, frameMs(next, 1.0));  // the scene became twice as dear
    }
    EXPECT_NEAR(quality.choose(true, 1024, 1).slices, 60, 1);
}

}  // namespace
}  // namespace dovetail
