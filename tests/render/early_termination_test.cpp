// Early ray termination (render/saturation_mask.h) and the fragment counts of
// FrameStats. The bound: a pixel stops once its transmittance T is below
// 1/1024 at a cut where what is left, S, is a whole composite in [0, 1], so
// the image moves by T |S - background| <= 1/1024 per channel. Both images
// composite the same draws up to the cut in the same order, so the float
// rounding between them is only the suffix's: fewer than 2 x 1024 draws of
// weight at most T, well under the 1e-5 added.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "render/gl_context.h"
#include "render/saturation_mask.h"
#include "render/slab_renderer.h"
#include "tests/render/counted_frame.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

constexpr double kBound = SaturationMask::kRemainingTransmittance + 1e-5;

// A dense gel (half opaque per mm) with translucent squares inside and an
// opaque one behind it, seen in perspective, the slab correction on.
Scene denseGelScene(int slices) {
    Scene scene = headOnScene(64, slices, false);
    scene.background = {0.2, 0.3, 0.9};
    scene.render.attenuationCorrection = true;
    scene.volumes.push_back(gelBox({0.9, 0.6, 0.3}, 0.5));
    scene.meshes.push_back(flatSquare(kBoxSize - 3.3, 30.0, {0.1, 0.9, 0.2, 0.6}));
    scene.meshes.push_back(flatSquare(kBoxSize - 1.1, 20.0, {0.9, 0.1, 0.8, 0.5}));
    scene.meshes.push_back(flatSquare(20.0, 40.0, {1.0, 1.0, 1.0, 1.0}));
    return scene;
}

// Termination on and off: no channel of any pixel further apart than the
// bound; returns the frame with it on.
CountedFrame expectWithinBound(Scene scene, const std::string& what) {
    scene.render.earlyTermination = false;
    CountedFrame off = renderCounted(scene);
    scene.render.earlyTermination = true;
    CountedFrame on = renderCounted(scene);
    EXPECT_LE(largestDifference(on.image, off.image), kBound) << what;
    EXPECT_EQ(off.stats.terminationPasses, 0) << what;
    EXPECT_EQ(off.stats.sliceFragmentsSkipped + off.stats.polygonFragmentsSkipped, 0u) << what;
    // Skipped fragments are those the frame shades without termination.
    EXPECT_EQ(on.stats.sliceFragmentsShaded + on.stats.sliceFragmentsSkipped, off.stats.sliceFragmentsShaded) << what;
    EXPECT_EQ(on.stats.polygonFragmentsShaded + on.stats.polygonFragmentsSkipped, off.stats.polygonFragmentsShaded)
        << what;
    return on;
}

}  // namespace

TEST(EarlyTermination, MovesNoPixelByMoreThanItsBoundInEveryOrder) {
    for (IntraSlabOrder order :
         {IntraSlabOrder::None, IntraSlabOrder::Bsp, IntraSlabOrder::Adaptive, IntraSlabOrder::PerPixel})
        for (int msaa : {1, 4}) {
            if (order == IntraSlabOrder::PerPixel && msaa > 1) continue;  // its lists are per pixel
            Scene scene = denseGelScene(64);
            scene.render.intraSlabOrder = order;
            scene.render.msaa = msaa;
            std::string what = std::string(intraSlabOrderName(order)) + ", msaa " + std::to_string(msaa);
            CountedFrame on = expectWithinBound(scene, what);
            // Not vacuous: the gel stops most of the box's pixels.
            EXPECT_GT(on.stats.terminationPasses, 0) << what;
            EXPECT_GT(on.stats.skippedShare(), 0.5) << what;
        }
}

// Orthographic, head on: the box covers exactly 64 x 64 pixels (1 mm each,
// its faces on pixel edges), so every slice shades 4096 fragments. At 0.5
// opacity per mm and 1 mm slabs the transmittance after k slices is 2^-k: the
// mask passes after 4 and 8 slices find none below 1/1024, the one after 12
// finds every pixel (2^-12), so each pixel shades 12 slices and skips 52.
TEST(EarlyTermination, CountsFollowTheClosedForm) {
    Scene scene = headOnScene(80, 64, true);
    scene.background = {0.1, 0.2, 0.3};
    scene.volumes.push_back(gelBox({0.9, 0.6, 0.3}, 0.5));
    scene.meshes.push_back(flatSquare(kBoxSize - 0.7, 32.0, {0.2, 0.9, 0.3, 0.5}));  // in front: shaded
    scene.meshes.push_back(flatSquare(10.3, 32.0, {0.9, 0.2, 0.3, 0.5}));            // deep: skipped
    scene.render.earlyTermination = true;
    CountedFrame on = renderCounted(scene);
    EXPECT_EQ(on.stats.sliceFragmentsShaded, 12u * 4096u);
    EXPECT_EQ(on.stats.sliceFragmentsSkipped, 52u * 4096u);
    EXPECT_EQ(on.stats.polygonFragmentsShaded, 32u * 32u);
    EXPECT_EQ(on.stats.polygonFragmentsSkipped, 32u * 32u);
    EXPECT_EQ(on.stats.terminationPasses, 15);  // after every 4 slices, not after the last
    // The stopped pixels against Beer-Lambert through the whole box (no
    // polygon at the corner pixel): within the bound.
    const glm::dvec3 rgb(0.9, 0.6, 0.3), background(0.1, 0.2, 0.3);
    const double t = std::pow(0.5, kBoxSize);
    glm::dvec3 exact = rgb * (1.0 - t) + background * t;
    glm::dvec3 got(on.image.at(10, 10));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], exact[c], kBound) << "channel " << c;

    scene.render.earlyTermination = false;
    CountedFrame off = renderCounted(scene);
    EXPECT_EQ(off.stats.sliceFragmentsShaded, 64u * 4096u);
    EXPECT_EQ(off.stats.polygonFragmentsShaded, 2u * 32u * 32u);
    EXPECT_LE(largestDifference(on.image, off.image), kBound);
}

// A faint gel never stops a pixel: the image is the same bit for bit.
TEST(EarlyTermination, ChangesNothingWhereNoPixelSaturates) {
    Scene scene = headOnScene(64, 64, false);
    scene.volumes.push_back(gelBox({0.9, 0.6, 0.3}, 0.02));
    scene.meshes.push_back(flatSquare(30.0, 30.0, {0.1, 0.9, 0.2, 0.6}));
    scene.render.earlyTermination = false;
    CountedFrame off = renderCounted(scene);
    scene.render.earlyTermination = true;
    CountedFrame on = renderCounted(scene);
    EXPECT_TRUE(sameBytes(on.image, off.image));
    EXPECT_EQ(on.stats.sliceFragmentsSkipped, 0u);
    EXPECT_GT(on.stats.terminationPasses, 0);
}

// The clinical scenes (a head CT with a cranial plate, an MRI with vessels
// and a scalpel) and the bench scene, in storage and bsp order.
TEST(EarlyTermination, MovesNoPixelOfTheSampleScenesByMoreThanItsBound) {
    for (auto& [name, scene] : loadSampleScenes()) {
        scene.render.width = scene.render.height = 160;
        scene.render.slices = 128;
        for (IntraSlabOrder order : {IntraSlabOrder::None, IntraSlabOrder::Bsp}) {
            scene.render.intraSlabOrder = order;
            expectWithinBound(scene, std::string(name) + ", " + intraSlabOrderName(order));
        }
    }
}
