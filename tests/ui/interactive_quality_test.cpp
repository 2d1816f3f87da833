// The interactive quality: what it picks for a frame cost of a fixed part
// plus a part in proportion to slices x pixels, as a slab frame's is on
// llvmpipe (ui/interactive_quality.h, ui/frame_time_model.h).
#include <gtest/gtest.h>

#include <cmath>

#include "ui/interactive_quality.h"

namespace dovetail {
namespace {

// A made-up renderer: `fixedMs` whatever the work, `msPerWork` per slice x
// pixel x sample, on a view of `width` x `height` pixels.
struct MadeUpRenderer {
    double fixedMs = 0.0;
    double msPerWork = 0.0;
    int width = 400, height = 400;

    double viewPixels() const { return double(width) * height; }
    // The image the viewer renders at `quality` (ui/viewer_window.cpp rounds each side).
    double pixels(const Quality& quality) const {
        return double(std::max(1L, std::lround(width * quality.resolutionScale))) *
               double(std::max(1L, std::lround(height * quality.resolutionScale)));
    }
    double ms(const Quality& quality) const {
        return fixedMs + msPerWork * quality.slices * pixels(quality) * quality.msaa;
    }
    double msAt(int slices) const { return ms(Quality{false, slices, 1, 1.0}); }
    void render(InteractiveQuality& controller, const Quality& quality, double slowdown = 1.0) const {
        controller.record(quality, pixels(quality), ms(quality) * slowdown);
    }
};

// 400 x 400 pixels: 2e-6 ms a slice and pixel is 0.32 ms a slice; with a
// 13 ms fixed part the 60 ms target holds (60 - 13) / 0.32 = 146.9 slices.
constexpr double kFixedMs = 13.0, kMsPerWork = 2e-6;

TEST(InteractiveQuality, IdleIsFullQuality) {
    InteractiveQuality quality(60.0);
    EXPECT_EQ(quality.choose(false, 320, 4, 160000.0), (Quality{true, 320, 4, 1.0}));
    quality.record({true, 320, 4, 1.0}, 160000.0, 6500.0);
    EXPECT_EQ(quality.choose(false, 320, 4, 160000.0), (Quality{true, 320, 4, 1.0}));
}

TEST(InteractiveQuality, NothingMeasuredStartsLow) {
    InteractiveQuality quality(60.0);
    EXPECT_EQ(quality.choose(true, 320, 4, 160000.0), (Quality{false, InteractiveQuality::minimumSlices, 1, 1.0}));
}

TEST(InteractiveQuality, FewerSlicesMeetTheTargetAfterOneFullFrame) {
    // Before any frame at one sample, the multisampled frame's ms over its
    // slices x pixels (proportional, its samples taken as free). Whether
    // samples cost in proportion (0.5 ms a slice and sample: 640 ms at 4) or
    // not at all (0.5 ms a slice: 160 ms), the first drag frame meets the
    // target: 60 / 2 = 30 slices take 15 ms, 60 / 0.5 = 120 slices 60 ms.
    MadeUpRenderer proportionalSamples{0.0, 0.5 / 160000.0};
    InteractiveQuality quality(60.0);
    proportionalSamples.render(quality, Quality{true, 320, 4, 1.0});
    Quality dragging = quality.choose(true, 320, 4, proportionalSamples.viewPixels());
    EXPECT_FALSE(dragging.full);
    EXPECT_EQ(dragging.msaa, 1);
    EXPECT_EQ(dragging.resolutionScale, 1.0);
    EXPECT_EQ(dragging.slices, 30);
    EXPECT_LE(proportionalSamples.ms(dragging), 60.0);

    InteractiveQuality freeSamples(60.0);
    freeSamples.record(Quality{true, 320, 4, 1.0}, 160000.0, 0.5 * 320);
    dragging = freeSamples.choose(true, 320, 4, 160000.0);
    EXPECT_EQ(dragging.slices, 120);
    EXPECT_LE(0.5 * dragging.slices, 60.0);
    // Never more than the plan's slices.
    EXPECT_EQ(quality.choose(true, 24, 4, proportionalSamples.viewPixels()).slices, 24);
}

TEST(InteractiveQuality, TheFixedPartIsLearnedFromFramesAtTwoSliceCounts) {
    // Two frames at 320 and 64 slices determine a = 13 ms and b exactly (the
    // medians of one slope and of two equal residuals), so the choice is
    // floor(146.9) = 146 slices: within the target, and 147 would not be.
    MadeUpRenderer renderer{kFixedMs, kMsPerWork};
    InteractiveQuality quality(60.0);
    renderer.render(quality, Quality{true, 320, 1, 1.0});
    renderer.render(quality, Quality{false, 64, 1, 1.0});
    EXPECT_TRUE(quality.fixedPartLearned());
    EXPECT_NEAR(quality.model().a, kFixedMs, 1e-9);  // rounding of a few ms-sized sums
    EXPECT_NEAR(quality.model().b, kMsPerWork, 1e-18);
    Quality next = quality.choose(true, 320, 1, renderer.viewPixels());
    EXPECT_EQ(next.slices, 146);
    EXPECT_EQ(next.resolutionScale, 1.0);
    EXPECT_LE(renderer.msAt(next.slices), 60.0);
    EXPECT_GT(renderer.msAt(next.slices + 1), 60.0);
    // The proportional estimate of the 64-slice frame (33.5 ms) would have
    // given 114 slices, of the 320-slice frame 166 (67 ms, over the target).
}

TEST(InteractiveQuality, ADragHoldsTheTargetFromItsSecondFrame) {
    // The idle frame (one sample) and the first drag frame, chosen by the
    // proportional estimate, are two work amounts: the second drag frame
    // already meets the target, and one slice more would not.
    MadeUpRenderer renderer{kFixedMs, kMsPerWork};
    InteractiveQuality quality(60.0);
    renderer.render(quality, Quality{true, 320, 1, 1.0});
    Quality first = quality.choose(true, 320, 1, renderer.viewPixels());
    EXPECT_GT(renderer.ms(first), 60.0) << "the proportional estimate reads the fixed part as slices";
    renderer.render(quality, first);
    Quality second = quality.choose(true, 320, 1, renderer.viewPixels());
    EXPECT_LE(renderer.ms(second), 60.0);
    EXPECT_GT(renderer.msAt(second.slices + 1), 60.0);
}

// Converges on the made-up renderer (frames at 320 slices, then `frames`
// drag frames) and returns the controller.
InteractiveQuality dragged(const MadeUpRenderer& renderer, int frames, int slowFrame = -1, double slowdown = 1.0) {
    InteractiveQuality quality(60.0);
    renderer.render(quality, Quality{true, 320, 1, 1.0});
    for (int frame = 0; frame < frames; ++frame)
        renderer.render(quality, quality.choose(true, 320, 1, renderer.viewPixels()), frame == slowFrame ? slowdown : 1.0);
    return quality;
}

TEST(InteractiveQuality, OneSlowFrameDoesNotCollapseTheQuality) {
    // One frame 5 times slower than the model (the machine busy a moment),
    // early in the drag (the idle frame still in the window) or late (all the
    // window at one work amount): the frames after it keep the slices that
    // meet the target. (Halfway towards the newest frame, the proportional
    // estimate went to a third.)
    MadeUpRenderer renderer{kFixedMs, kMsPerWork};
    for (int slowFrame : {1, 3, 12}) {
        InteractiveQuality quality = dragged(renderer, slowFrame + 1, slowFrame, 5.0);
        for (int after = 0; after < 10; ++after) {
            Quality next = quality.choose(true, 320, 1, renderer.viewPixels());
            EXPECT_EQ(next.slices, 146) << "slow frame " << slowFrame << ", frame " << after << " after it";
            renderer.render(quality, next);
        }
    }
}

TEST(InteractiveQuality, ASlowIdleFrameDoesNotMoveTheNextDragsChoice) {
    // The full frame after a drag, twice as slow as the model (it may pay
    // for a change), makes half the window's separated pairs wrong: their
    // median slope is off (and its fixed part below 0), but that line fits
    // the window worse than the one learned, which stays: the next drag's
    // choice holds, on this view and on a larger one.
    MadeUpRenderer renderer{kFixedMs, kMsPerWork};
    InteractiveQuality quality = dragged(renderer, 4);
    renderer.render(quality, Quality{true, 320, 1, 1.0}, 2.0);
    EXPECT_TRUE(quality.fixedPartLearned());
    EXPECT_NEAR(quality.model().a, kFixedMs, 1e-9);
    EXPECT_EQ(quality.choose(true, 320, 1, renderer.viewPixels()).slices, 146);
    MadeUpRenderer larger = renderer;
    larger.width = 800;
    larger.height = 600;
    EXPECT_EQ(quality.choose(true, 320, 1, larger.viewPixels()).slices, 48);  // (60 - 13) / 0.96 = 48.96
}

TEST(InteractiveQuality, TheTargetIsMetAfterAChangeOfViewSize) {
    // The model is per pixel of the image rendered: learned at 400 x 400, it
    // holds on another view without a frame there.
    MadeUpRenderer learnedOn{kFixedMs, kMsPerWork};
    for (auto [width, height] : {std::pair{800, 600}, std::pair{200, 200}, std::pair{1000, 200}}) {
        InteractiveQuality quality = dragged(learnedOn, 4);
        MadeUpRenderer resized = learnedOn;
        resized.width = width;
        resized.height = height;
        Quality next = quality.choose(true, 1024, 1, resized.viewPixels());
        EXPECT_EQ(next.resolutionScale, 1.0);
        EXPECT_LE(resized.ms(next), 60.0) << width << " x " << height;
        EXPECT_GT(resized.msAt(next.slices + 1), 60.0) << width << " x " << height;
    }
}

TEST(InteractiveQuality, BelowTheMinimumSlicesTheResolutionDrops) {
    // 1600 x 1200 pixels: 3.84 ms a slice, 24 slices take 105 ms. The
    // resolution drops to sqrt(47 / (3.84 x 24)) = 71% of each side, which
    // meets the target up to the rounding of each side to whole pixels (half
    // a pixel of 1143 and 857: 0.1% of the 47 ms, 0.05 ms).
    MadeUpRenderer renderer{kFixedMs, kMsPerWork, 1600, 1200};
    InteractiveQuality quality = dragged(renderer, 3);
    Quality next = quality.choose(true, 320, 1, renderer.viewPixels());
    EXPECT_EQ(next.slices, InteractiveQuality::minimumSlices);
    EXPECT_NEAR(next.resolutionScale, std::sqrt(47.0 / (3.84 * 24)), 1e-9);
    EXPECT_NEAR(renderer.ms(next), 60.0, 0.05);
}

TEST(InteractiveQuality, AtTheLowestResolutionSlicesDropAgain) {
    // 100 ms a slice at full size: 24 slices would need a scale of 0.16, below the lowest.
    InteractiveQuality quality(60.0);
    MadeUpRenderer renderer{0.0, 100.0 / 160000.0};
    renderer.render(quality, Quality{false, 24, 1, InteractiveQuality::lowestScale});
    Quality next = quality.choose(true, 320, 1, renderer.viewPixels());
    EXPECT_EQ(next.resolutionScale, InteractiveQuality::lowestScale);
    EXPECT_EQ(next.slices, 9);  // 60 ms / (100 ms x 0.25^2) = 9.6
    EXPECT_LE(renderer.ms(next), 60.0);
    // Dearer still: never fewer than the floor.
    InteractiveQuality dear(60.0);
    MadeUpRenderer dearer{0.0, 1000.0 / 160000.0};
    dearer.render(dear, Quality{false, 24, 1, InteractiveQuality::lowestScale});
    EXPECT_EQ(dear.choose(true, 320, 1, dearer.viewPixels()).slices, InteractiveQuality::fewestSlices);
    // A fixed part over the target: nothing meets it, the floors.
    MadeUpRenderer fixed{80.0, kMsPerWork};
    InteractiveQuality overFixed = dragged(fixed, 3);
    EXPECT_EQ(overFixed.choose(true, 320, 1, fixed.viewPixels()),
              (Quality{false, InteractiveQuality::fewestSlices, 1, InteractiveQuality::lowestScale}));
}

TEST(InteractiveQuality, FollowsAChangeOfCost) {
    // The scene becomes twice as dear, fixed part and slices alike: within
    // a few frames the choice is again the one that meets the target.
    MadeUpRenderer cheap{kFixedMs, kMsPerWork};
    InteractiveQuality quality = dragged(cheap, 6);
    MadeUpRenderer dear{2 * kFixedMs, 2 * kMsPerWork};
    for (int frame = 0; frame < 12; ++frame) dear.render(quality, quality.choose(true, 320, 1, dear.viewPixels()));
    Quality next = quality.choose(true, 320, 1, dear.viewPixels());
    EXPECT_LE(dear.ms(next), 60.0);
    EXPECT_GT(dear.msAt(next.slices + 1), 60.0);  // (60 - 26) / 0.64 = 53.1: 53 slices
}

TEST(InteractiveQuality, MultisampledFramesDoNotMoveTheLearnedModel) {
    // Idle frames with 4 samples cost other than 4 times one (here 1.5
    // times): fitted, they would bend the line the drags are chosen by.
    MadeUpRenderer renderer{kFixedMs, kMsPerWork};
    InteractiveQuality quality = dragged(renderer, 4);
    const TimeModel learned = quality.model();
    for (int frame = 0; frame < 3; ++frame)
        quality.record(Quality{true, 320, 4, 1.0}, renderer.viewPixels(), 1.5 * renderer.msAt(320));
    EXPECT_EQ(quality.model().a, learned.a);
    EXPECT_EQ(quality.model().b, learned.b);
    EXPECT_EQ(quality.choose(true, 320, 4, renderer.viewPixels()).slices, 146);
}

}  // namespace
}  // namespace dovetail
