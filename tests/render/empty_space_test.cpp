// Empty-space skipping (render.empty_space_skipping, render/frame_slices.h):
// the slices are cut from the visible bricks merged into disjoint boxes
// instead of the box around them. Where the medium is not empty every sample
// is the same one, at the same pixel, so the image may only move by float
// rounding (MSAA 1), and the fragments it spares are those of the empty
// bricks, against closed forms.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "render/slab_renderer.h"
#include "tests/render/counted_frame.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

using Frame = CountedFrame;

// A 64^3 volume of 1 mm voxels over [0, 64]^3 mm (4^3 bricks of 16) whose
// voxel (x, y, z) holds value(x, y, z); the transfer function is empty up to
// 0.5 and rises to 0.25 opacity per mm at 1.
template <typename Value>
Volume fieldVolume(Value value) {
    Volume volume = gelBox({0.9, 0.6, 0.3}, 0.1);
    volume.voxels.allocate(ScalarType::Float32, 64 * 64 * 64);
    for (int z = 0; z < 64; ++z)
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x)
                volume.voxels.set<float>((static_cast<size_t>(z) * 64 + y) * 64 + x, static_cast<float>(value(x, y, z)));
    volume.transfer.points = {{0.0, {0.9, 0.6, 0.3, 0.0}}, {0.5, {0.9, 0.6, 0.3, 0.0}}, {1.0, {0.3, 0.7, 1.0, 0.25}}};
    return volume;
}

// Two soft balls in an empty volume: most bricks empty, some inside the box
// around the visible ones.
Volume twoBalls() {
    return fieldVolume([](int x, int y, int z) {
        auto ball = [&](glm::dvec3 centre, double radius) {
            double d = glm::length(glm::dvec3(x, y, z) - centre) / radius;
            return std::max(0.0, 1.0 - d * d);
        };
        return std::max(ball({18, 18, 44}, 15), ball({46, 44, 18}, 13));
    });
}

// The balls seen from a corner in perspective, with translucent squares in the
// medium and in the empty space between the balls.
Scene ballsScene() {
    Scene scene = headOnScene(96, 48, false);
    scene.camera.eye = {150, 120, 190};
    scene.camera.center = {32, 32, 32};
    scene.camera.fovDegrees = 32;
    scene.background = {0.1, 0.1, 0.2};
    scene.render.attenuationCorrection = true;
    scene.volumes.push_back(twoBalls());
    scene.meshes.push_back(flatSquare(44.3, 30.0, {0.1, 0.9, 0.2, 0.5}));
    scene.meshes.push_back(flatSquare(30.7, 50.0, {0.9, 0.1, 0.8, 0.4}));
    return scene;
}

Frame renderWithSkipping(Scene scene, bool skipping) {
    scene.render.emptySpaceSkipping = skipping;
    return renderCounted(scene);
}

}  // namespace

// Not vacuous: the balls' box holds empty bricks, and skipping spares them.
TEST(EmptySpaceSkipping, SparesTheEmptyBricksInsideTheBound) {
    Frame on = renderWithSkipping(ballsScene(), true);
    Frame off = renderWithSkipping(ballsScene(), false);
    EXPECT_GT(on.stats.proxyBoxes, 1);
    EXPECT_EQ(off.stats.proxyBoxes, 1);
    EXPECT_GT(on.stats.emptySpaceSkippedShare(), 0.2);
    EXPECT_EQ(off.stats.sliceFragmentsOutsideProxy, 0u);
    EXPECT_EQ(on.stats.sliceFragmentsInBound, off.stats.sliceFragmentsInBound);
}

// Every intra-slab order, pre-integration on and off, MSAA 1 and 4.
// MSAA 1: each pixel's sample of a slice is taken at its centre, by whichever
// polygon covers it, so the values differ only by the rounding of the
// interpolated texture coordinates (float: 6e-8 of the volume's 64 voxels, so
// 4e-6 voxel), times the field's steepest slope (2/13 per voxel) and the
// transfer function's (0.5 opacity per unit): about 3e-7 per sample, under
// 2e-5 over 48 slices; 1e-4 holds it. The shaded slice fragments are then the
// very same ones. MSAA 4: skipping is not applied (a pixel a box edge crossed
// would be shaded at each polygon's centroid of samples), so the image is the
// same bit for bit.
TEST(EmptySpaceSkipping, ChangesNoPixelInAnyOrderBeyondRounding) {
    for (IntraSlabOrder order :
         {IntraSlabOrder::None, IntraSlabOrder::Bsp, IntraSlabOrder::Adaptive, IntraSlabOrder::PerPixel})
        for (bool preintegration : {false, true})
            for (int msaa : {1, 4}) {
                if (order == IntraSlabOrder::PerPixel && msaa > 1) continue;  // its lists are per pixel
                Scene scene = ballsScene();
                scene.render.intraSlabOrder = order;
                scene.render.preintegration = preintegration;
                scene.render.msaa = msaa;
                std::string what = std::string(intraSlabOrderName(order)) + (preintegration ? ", pre-integrated" : "") +
                                   ", msaa " + std::to_string(msaa);
                Frame on = renderWithSkipping(scene, true);
                Frame off = renderWithSkipping(scene, false);
                if (msaa > 1) {
                    EXPECT_EQ(on.stats.proxyBoxes, 1) << what;
                    EXPECT_TRUE(sameBytes(on.image, off.image)) << what;
                    continue;
                }
                EXPECT_GT(on.stats.emptySpaceSkippedShare(), 0.1) << what;
                EXPECT_LE(largestDifference(on.image, off.image), 1e-4) << what;
                EXPECT_EQ(on.stats.sliceFragmentsShaded, off.stats.sliceFragmentsShaded) << what;
            }
}

// A volume whose voxels are 0 in the octant x, y, z < 32 (index) and 1 beyond
// it, with 0.5 on the octant's outer voxel layer: the octant's 8 bricks, whose
// samples blend at most those voxels, are empty (the transfer function is 0 up
// to 0.5), and all the others hold medium. So the skipped region is the
// octant's bounds exactly, [0, 32]^3 mm, one eighth of the box.
Volume emptyOctant() {
    return fieldVolume([](int x, int y, int z) {
        if (x < 32 && y < 32 && z < 32) return 0.0;
        if (x <= 32 && y <= 32 && z <= 32) return 0.5;
        return 1.0;
    });
}

// Orthographic, head on: the box covers 64 x 64 pixels of 1 mm, every slice
// 4096 fragments, and the octant a quarter of those of the slices in its half
// of the depth, z in [0, 32) mm (64 slices of 1 mm: 32 of them): 1/8 of the
// fragments exactly, as the octant's share of the box.
TEST(EmptySpaceSkipping, SkipsAnEmptyOctantsShareExactlyHeadOn) {
    Scene scene = headOnScene(80, 64, true);
    scene.volumes.push_back(emptyOctant());
    Frame on = renderWithSkipping(scene, true);
    EXPECT_EQ(on.stats.sliceFragmentsInBound, 64u * 4096u);
    EXPECT_EQ(on.stats.sliceFragmentsOutsideProxy, 32u * 1024u);
    EXPECT_DOUBLE_EQ(on.stats.emptySpaceSkippedShare(), 1.0 / 8.0);
    Frame off = renderWithSkipping(scene, false);
    EXPECT_EQ(off.stats.sliceFragmentsInBound, 64u * 4096u);
    EXPECT_EQ(off.stats.sliceFragmentsOutsideProxy, 0u);
    EXPECT_LE(largestDifference(on.image, off.image), 1e-4);
}

// In perspective, head on, each slice's cut of the octant is a quarter of its
// cut of the box (both squares scale alike with depth), so the share is still
// 1/8 but for the pixels on the octant's projected edges: at most its
// perimeter over the slice's area per slice, 2 x 2 x side / side^2 = 4 / side
// for the quarter's side (the box's half side in pixels), plus one slice of
// 64 for a plane through the octant's back face: 1/8 of 1/32.
TEST(EmptySpaceSkipping, SkipsAnEmptyOctantsShareInPerspective) {
    Scene scene = headOnScene(200, 64, false);
    scene.volumes.push_back(emptyOctant());
    Frame on = renderWithSkipping(scene, true);
    // The octant's far slices are the smallest: its half side at depth 200 mm
    // of a 20 degree view 200 pixels high.
    double pixelsPerMm = 200.0 / (2.0 * 200.0 * std::tan(glm::radians(10.0)));
    double halfSide = 32.0 * pixelsPerMm;
    double tolerance = 1.0 / 8.0 * (4.0 / halfSide + 1.0 / 32.0);
    EXPECT_NEAR(on.stats.emptySpaceSkippedShare(), 1.0 / 8.0, tolerance);
    Frame off = renderWithSkipping(scene, false);
    EXPECT_LE(largestDifference(on.image, off.image), 1e-4);
}

// A hole inside: the voxels [16, 31]^3 are 0 and their one-voxel shell 0.5, all
// else 1, so only brick (1, 1, 1) is empty and the bound is the whole box. Its
// bounds [16, 32]^3 mm, head on and orthographic: 16 x 16 pixels in the 16 of
// 64 slices whose planes are in it: 1/64 of the fragments. The boxes around
// it may not cover a sample twice, nor leave one out.
TEST(EmptySpaceSkipping, SkipsAHoleInsideTheBoundExactly) {
    Scene scene = headOnScene(80, 64, true);
    scene.volumes.push_back(fieldVolume([](int x, int y, int z) {
        auto inside = [&](int low, int high) { return x >= low && x <= high && y >= low && y <= high && z >= low && z <= high; };
        if (inside(16, 31)) return 0.0;
        return inside(15, 32) ? 0.5 : 1.0;
    }));
    Frame on = renderWithSkipping(scene, true);
    EXPECT_GT(on.stats.proxyBoxes, 1);
    EXPECT_EQ(on.stats.sliceFragmentsInBound, 64u * 4096u);
    EXPECT_EQ(on.stats.sliceFragmentsOutsideProxy, 16u * 256u);
    Frame off = renderWithSkipping(scene, false);
    EXPECT_EQ(on.stats.sliceFragmentsShaded, off.stats.sliceFragmentsShaded);
    EXPECT_LE(largestDifference(on.image, off.image), 1e-4);
}

// The clinical scenes (a head CT with a cranial plate; an MRI and vessels on
// its grid, with a scalpel) and the bench scene, with and without
// pre-integration, MSAA 1. Inside the medium the MSAA 1 bound holds. Where the
// medium reaches the bound's faces (the bench scene's noise), a box's cut meets
// the outline of the bound's cut along a part of its edge, and the rasteriser
// snaps each polygon's corners to 1/256 pixel on its own: a sample within that
// of the outline may fall inside one and outside the other. So at most
// perimeter / 256 samples a slice (the outline of a cut is under 4 image sides)
// may gain or lose that slice, and only those pixels may move by more.
TEST(EmptySpaceSkipping, ChangesNoPixelOfTheSampleScenes) {
    for (auto& [name, scene] : loadSampleScenes()) {
        const int side = 128, slices = 96;
        scene.render.width = scene.render.height = side;
        scene.render.slices = slices;
        scene.render.msaa = 1;
        const double outlineSamples = slices * 4.0 * side / 256.0;
        for (bool preintegration : {false, true}) {
            scene.render.preintegration = preintegration;
            std::string what = std::string(name) + (preintegration ? ", pre-integrated" : "");
            Frame on = renderWithSkipping(scene, true);
            Frame off = renderWithSkipping(scene, false);
            size_t moved = 0;
            for (size_t i = 0; i < on.image.pixels.size(); ++i)
                for (int c = 0; c < 3; ++c)
                    if (std::abs(on.image.pixels[i][c] - off.image.pixels[i][c]) > 1e-4) {
                        ++moved;
                        break;
                    }
            EXPECT_LE(double(moved), outlineSamples) << what;
            double shadedChange = std::abs(double(on.stats.sliceFragmentsShaded) - double(off.stats.sliceFragmentsShaded));
            EXPECT_LE(shadedChange, outlineSamples) << what;
            if (!preintegration) {
                EXPECT_GT(on.stats.emptySpaceSkippedShare(), 0.05) << what;
            }
            std::cerr << what << ": " << on.stats.proxyBoxes << " boxes, skipped share "
                      << on.stats.emptySpaceSkippedShare() << ", " << moved << " pixels moved by over 1e-4, largest "
                      << largestDifference(on.image, off.image) << "\n";
        }
    }
}

// The boxes around a hole meet in T-junctions inside the medium, seen
// obliquely: every sample there must be shaded once, as without skipping (a
// long edge against two short ones, snapped apart, would cover some twice
// and some never). The medium stops 3 voxels short of the volume's faces
// (0.5 there: empty by the transfer function, yet in visible bricks), so the
// outline of the bound's cut, where snapping may move a sample either way,
// has no medium. Two cuts' coinciding corners come from different box edges
// and may differ in their last bit, so a shared edge may still move a sample
// lying within about 1e-7 pixel of it: a handful in these 6.9 million (one
// seen); the slivers of unshared T-junctions move more, and move the image.
TEST(EmptySpaceSkipping, ShadesEverySampleOnceWhereBoxesMeet) {
    Scene scene = headOnScene(400, 256, false);
    scene.camera.eye = {143, 121, 187};
    scene.camera.center = {32, 32, 32};
    scene.camera.fovDegrees = 32;
    scene.volumes.push_back(fieldVolume([](int x, int y, int z) {
        auto inside = [&](int low, int high) { return x >= low && x <= high && y >= low && y <= high && z >= low && z <= high; };
        if (inside(16, 31)) return 0.0;
        if (inside(15, 32) || !inside(3, 60)) return 0.5;
        return 1.0;
    }));
    Frame on = renderWithSkipping(scene, true);
    Frame off = renderWithSkipping(scene, false);
    EXPECT_GT(on.stats.proxyBoxes, 1);
    EXPECT_GT(on.stats.sliceFragmentsOutsideProxy, 0u);
    EXPECT_LE(std::abs(double(on.stats.sliceFragmentsShaded) - double(off.stats.sliceFragmentsShaded)), 4.0);
    EXPECT_LE(largestDifference(on.image, off.image), 1e-4);
}
