// Where and when early termination marks (render/saturation_mask.h): after a
// bucket, every SaturationMask::kSlicesBetweenPasses slices, where the
// transmittance T is under kRemainingTransmittance = 1/1024. Each test below
// is built so that a mark placed elsewhere, more often or at another
// threshold moves a pixel by more than the rule's bound, or stops pixels the
// closed form says are live.
//
// The set-up: the box seen head-on in an orthographic view of 2 mm pixels
// (it covers pixels 4..35 in x and y, 32 x 32 = 1024 pixels, its faces on
// pixel edges), 8 slices of 8 mm. Slice k from the front (k = 1..8) stands
// for the medium from 8 (k - 1) to 8 k mm; the first mask pass comes after
// the 4th slice's bucket, 32 mm in, and there is no other (the next would
// follow the last bucket, where nothing is left to skip). A gel of opacity a
// per mm, transmittance tau = 1 - a per mm: T = tau^32 at the pass.
//
// The bound: a marked pixel moves by T |S - background| <= 1/1024, S in [0, 1]
// (saturation_mask.h), plus the float rounding of the few draws after the
// mark (1e-5, as in early_termination_test.cpp).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "render/saturation_mask.h"
#include "tests/render/counted_frame.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

constexpr double kBound = SaturationMask::kRemainingTransmittance + 1e-5;
constexpr int kSlices = 8;
constexpr double kSpacing = kBoxSize / kSlices;  // 8 mm
constexpr int kBoxPixels = 32 * 32;
constexpr int kSlicesBeforePass = SaturationMask::kSlicesBetweenPasses;  // 4: the pass 32 mm in
// A square 40 mm wide covers 20 x 20 pixels (its edges on pixel edges).
constexpr double kSquareSize = 40.0;
constexpr int kSquarePixels = 20 * 20;

Scene eightSliceScene(const glm::dvec3& gelColor, double alphaPerMm) {
    Scene scene = headOnScene(40, kSlices, true);
    scene.background = {0.0, 0.0, 0.0};
    scene.volumes.push_back(gelBox(gelColor, alphaPerMm));
    return scene;
}

// The same scene with termination off and on.
struct OffAndOn {
    CountedFrame off, on;
};

OffAndOn renderOffAndOn(Scene scene) {
    scene.render.earlyTermination = false;
    OffAndOn frames;
    frames.off = renderCounted(scene);
    scene.render.earlyTermination = true;
    frames.on = renderCounted(scene);
    return frames;
}

// The opacity per mm whose transmittance over the first pass's 32 mm is `transmittance`.
double alphaReaching(double transmittance) {
    return 1.0 - std::pow(transmittance, 1.0 / (kSlicesBeforePass * kSpacing));
}

// A square just behind the 4th slice's plane (0.1 mm behind it, 28.1 mm
// into the box), so inside the share of that slice which lies behind the
// square: the slab correction gives it the colour (c - a m) / (1 - a_m)
// (polygon.frag), which only the 4th slice, drawn before it, makes right.
// With a = 0.2 per mm (tau = 0.8): after the 4th slice T = 0.8^32 =
// 0.81 / 1024, under the threshold; the square itself, white over a dark
// gel, is seen through 0.8^28.1 = 1.93 / 1024 and adds 1.7 / 1024 to a
// pixel. A mark between the 4th slice and its bucket would drop it:
// beyond the bound.
constexpr double kSquareDepthInBox = 3.5 * kSpacing + 0.1;
const glm::dvec3 kDarkGel(0.1, 0.1, 0.1);
constexpr double kDenseAlpha = 0.2;

Scene squareBehindTheFourthSlice(float squareAlpha) {
    Scene scene = eightSliceScene(kDarkGel, kDenseAlpha);
    scene.render.attenuationCorrection = true;
    scene.meshes.push_back(flatSquare(kBoxSize - kSquareDepthInBox, kSquareSize, {1.0f, 1.0f, 1.0f, squareAlpha}));
    return scene;
}

// Beer-Lambert at a pixel of the square: the gel in front of it, the square
// (opacity `alpha`, white), the gel behind it, a black background. The slab
// correction makes the slices exact for a constant medium (orthographic:
// every slab is 8 mm of it), so GL meets it to float.
double squarePixelClosedForm(double alpha) {
    const double tau = 1.0 - kDenseAlpha, front = std::pow(tau, kSquareDepthInBox),
                 back = std::pow(tau, kBoxSize - kSquareDepthInBox);
    return kDarkGel.x * (1 - front) + front * (alpha + (1 - alpha) * kDarkGel.x * (1 - back));
}

}  // namespace

TEST(EarlyTerminationPlacement, ASquareJustBehindTheMarkedSliceIsStillComposited) {
    ASSERT_LT(std::pow(1.0 - kDenseAlpha, 32.0), SaturationMask::kRemainingTransmittance);  // marked at 32 mm
    ASSERT_GT(std::pow(1.0 - kDenseAlpha, kSquareDepthInBox) * (1 - kDarkGel.x), 1.5 * kBound);  // the square counts
    Scene scene = squareBehindTheFourthSlice(0.99f);
    OffAndOn frames = renderOffAndOn(scene);
    EXPECT_LE(largestDifference(frames.on.image, frames.off.image), kBound);
    const double expected = squarePixelClosedForm(0.99);
    EXPECT_NEAR(frames.off.image.at(20, 20).r, expected, 1e-4);
    EXPECT_NEAR(frames.on.image.at(20, 20).r, expected, kBound);
    // One pass, after the 4th bucket: every box pixel stops there (the
    // square's are under it too), so the 4 slices behind are skipped and the
    // square, drawn before the pass, is shaded in all its pixels.
    EXPECT_EQ(frames.on.stats.terminationPasses, 1);
    EXPECT_EQ(frames.on.stats.sliceFragmentsShaded, uint64_t(kSlicesBeforePass * kBoxPixels));
    EXPECT_EQ(frames.on.stats.sliceFragmentsSkipped, uint64_t((kSlices - kSlicesBeforePass) * kBoxPixels));
    EXPECT_EQ(frames.on.stats.polygonFragmentsShaded, uint64_t(kSquarePixels));
    EXPECT_EQ(frames.on.stats.polygonFragmentsSkipped, 0u);
}

// The same square opaque: it is not bucketed but drawn at the end (its
// colour under everything in front of it), with the same correction. Its
// pixels must not be stopped by the pass after the 4th bucket, which lies
// before the square's own slab ends; the rest of the box is.
TEST(EarlyTerminationPlacement, AnOpaqueSquareJustBehindTheMarkedSliceIsStillComposited) {
    Scene scene = squareBehindTheFourthSlice(1.0f);
    OffAndOn frames = renderOffAndOn(scene);
    EXPECT_LE(largestDifference(frames.on.image, frames.off.image), kBound);
    const double expected = squarePixelClosedForm(1.0);
    EXPECT_NEAR(frames.off.image.at(20, 20).r, expected, 1e-4);
    EXPECT_NEAR(frames.on.image.at(20, 20).r, expected, kBound);
    EXPECT_EQ(frames.on.stats.terminationPasses, 1);
    // The slices behind the square fail the depth test with or without the
    // mark; those of the other box pixels are skipped.
    EXPECT_EQ(frames.on.stats.sliceFragmentsShaded, uint64_t(kSlicesBeforePass * kBoxPixels));
    EXPECT_EQ(frames.on.stats.sliceFragmentsSkipped,
              uint64_t((kSlices - kSlicesBeforePass) * (kBoxPixels - kSquarePixels)));
}

// The threshold from both sides: a white gel over black whose transmittance
// at the pass is 1.2 / 1024 must not be stopped (were it, the pixel would
// lose T S = 1.2 / 1024 x 0.99, beyond the bound), one at 0.85 / 1024 must.
// A threshold of 1/512 or 1/2048 fails one of the two.
TEST(EarlyTerminationPlacement, StopsExactlyThePixelsUnderTheThreshold) {
    const glm::dvec3 white(1.0, 1.0, 1.0);
    struct Case {
        double transmittanceAtPass;
        bool stopped;
    };
    for (Case c : {Case{1.2 / 1024, false}, Case{0.85 / 1024, true}}) {
        const std::string what = "transmittance " + std::to_string(c.transmittanceAtPass * 1024) + " / 1024";
        OffAndOn frames = renderOffAndOn(eightSliceScene(white, alphaReaching(c.transmittanceAtPass)));
        EXPECT_LE(largestDifference(frames.on.image, frames.off.image), kBound) << what;
        EXPECT_EQ(frames.on.stats.terminationPasses, 1) << what;
        const uint64_t behind = uint64_t((kSlices - kSlicesBeforePass) * kBoxPixels);
        EXPECT_EQ(frames.on.stats.sliceFragmentsSkipped, c.stopped ? behind : 0u) << what;
        EXPECT_EQ(frames.on.stats.sliceFragmentsShaded + frames.on.stats.sliceFragmentsSkipped,
                  uint64_t(kSlices * kBoxPixels))
            << what;
    }
}

// Every 4 slices, not every slice: a gel whose transmittance falls under
// the threshold after 2 slices (16 mm) still has its 3rd and 4th slices
// shaded; the pass after the 4th stops the pixels.
TEST(EarlyTerminationPlacement, MarksEveryFourSlicesNotEverySlice) {
    const double alpha = 1.0 - std::pow(0.5 / 1024, 1.0 / (2 * kSpacing));  // T = 0.5 / 1024 after 16 mm
    OffAndOn frames = renderOffAndOn(eightSliceScene({0.9, 0.6, 0.3}, alpha));
    EXPECT_LE(largestDifference(frames.on.image, frames.off.image), kBound);
    EXPECT_EQ(frames.on.stats.terminationPasses, 1);
    EXPECT_EQ(frames.on.stats.sliceFragmentsShaded, uint64_t(kSlicesBeforePass * kBoxPixels));
}
