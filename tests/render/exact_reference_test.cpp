// The exact reference is the yardstick of docs/accuracy.md, so it must be
// converged: its step comes from the volumes (voxel size, transfer function
// steepness), never from the slice count the GL renderer is asked for, and
// halving it moves no pixel by more than the bound below.
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "io/scene_file.h"
#include "render/error_metrics.h"
#include "render/reference/reference_renderer.h"
#include "scene/procedural.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

Scene loadCase(const std::string& name, int size) {
    Scene scene = loadSceneFile((std::filesystem::path(DOVETAIL_SOURCE) / "tests/scenes" / (name + ".json")).string());
    scene.render.width = scene.render.height = size;
    return scene;
}

// A steep case of its own: a binary shell of value 1000 in gel, seen
// obliquely, with a transfer function that has a thin band (1% of the
// scalar range wide, which the data crosses within a few hundredths of a
// voxel) and turns opaque over 5% of the range.
Scene steepShellScene() {
    Scene scene = headOnScene(48, 64, false);
    Volume shell;
    ProceduralVolume description;
    description.shape = VolumeShape::Shell;
    description.dims = glm::ivec3(48);
    description.spacing = glm::dvec3(1.3, 1.3, 0.7);
    description.value = 1000.0;
    generateVolume(description, shell);
    shell.transfer.points = {{0.0, {0.2, 0.3, 0.9, 0.0}},   {300.0, {0.9, 0.8, 0.2, 0.0}},
                             {305.0, {0.9, 0.8, 0.2, 0.6}}, {310.0, {0.9, 0.8, 0.2, 0.0}},
                             {700.0, {1.0, 0.9, 0.7, 0.0}}, {750.0, {1.0, 1.0, 1.0, 1.0}}};
    scene.volumes.push_back(shell);
    scene.volumes.push_back(gelBox({0.3, 0.5, 0.9}, 0.02));
    scene.camera.eye = {110.0, -40.0, 150.0};
    return scene;
}

// Two gel boxes one behind the other with a gap, seen in perspective from
// aside, so that rays enter and leave each box between the steps.
Scene twoBoxesScene() {
    Scene scene = headOnScene(24, 16, false);
    scene.background = {0.1, 0.1, 0.1};
    Volume front = gelBox({0.9, 0.5, 0.1}, 0.03), back = gelBox({0.1, 0.4, 0.9}, 0.05);
    front.transform = glm::dmat4(1.0);
    front.transform[2][2] = 0.3;  // 64 x 64 x 19.2 mm
    front.transform[3] = glm::dvec4(0.0, 0.0, 40.0, 1.0);
    back.transform[2][2] = 0.5;  // 64 x 64 x 32 mm
    scene.volumes = {front, back};
    return scene;
}

std::vector<std::pair<std::string, Scene>> testScenes(int size) {
    return {{"two_overlapping_volumes", loadCase("two_overlapping_volumes", size)},
            {"opacity_0_and_1", loadCase("opacity_0_and_1", size)},
            {"camera_inside_volume", loadCase("camera_inside_volume", size)},
            {"steep_shell", steepShellScene()},
            {"two_boxes", twoBoxesScene()}};
}

ReferenceOptions exactWithStep(double stepFraction) {
    ReferenceOptions options;
    options.stepFraction = stepFraction;
    return options;
}

}  // namespace

// 1 slice and 256 slices: the same image, bit for bit (before, the step was
// 1/8 of the slice spacing and one slice was off by up to 37/255 here).
TEST(ExactReference, DoesNotDependOnTheSliceCount) {
    for (auto [label, scene] : testScenes(48)) {
        scene.render.slices = 1;
        Image one = renderReference(scene, ReferenceOptions{});
        scene.render.slices = 256;
        Image many = renderReference(scene, ReferenceOptions{});
        EXPECT_EQ(compareImages(one, many).maxAbs, 0.0) << label;
    }
}

// Halving the step. The reference is meant to be within 0.25/255 of the
// converged image on every pixel. Where the medium is smooth its error is
// second order in the step (the trapezoid rule: a quarter at half the step);
// where the step is refined by tolerance (a jump of the transfer function
// into opacity) it is first order (a half). Either way the error at the
// default step is at most twice what halving it changes, so that change must
// stay within 0.125/255. (Measured: at most 0.05/255 on these scenes.)
TEST(ExactReference, HalvingTheStepMovesNoPixelBeyondItsBound) {
    const double fraction = ReferenceOptions{}.stepFraction;
    for (const auto& [label, scene] : testScenes(64)) {
        ErrorMetrics change =
            compareImages(renderReference(scene, exactWithStep(fraction)), renderReference(scene, exactWithStep(fraction / 2)));
        EXPECT_LE(change.maxAbs, 0.125 / 255) << label;
        ::testing::Test::RecordProperty(label + "_halving_change", std::to_string(change.maxAbs));
    }
}

// Beer-Lambert through two boxes with a gap: the colour at the centre pixel,
// whose ray runs along the axis through 19.2 mm of the front box and 32 mm of
// the back one, and nothing between them (the integration is cut where a
// volume begins and ends).
TEST(ExactReference, SeparateVolumesMatchBeerLambert) {
    Scene scene = twoBoxesScene();
    scene.render.width = scene.render.height = 25;  // a centre pixel on the axis
    Image image = renderReference(scene, ReferenceOptions{});
    double frontDepth = std::exp(-extinction(0.03) * 19.2), backDepth = std::exp(-extinction(0.05) * 32.0);
    for (int c = 0; c < 3; ++c) {
        double behind = glm::dvec3(0.1, 0.4, 0.9)[c] * (1 - backDepth) + backDepth * scene.background[c];
        double expected = glm::dvec3(0.9, 0.5, 0.1)[c] * (1 - frontDepth) + frontDepth * behind;
        EXPECT_NEAR(image.at(12, 12)[c], expected, 1e-6);  // the exp of a constant medium is exact; float output
    }
}
