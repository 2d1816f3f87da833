#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "scene/procedural.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

// Overlapping volumes: extinctions add and emission mixes in proportion to
// extinction, so over a length L the colour is
// (s1 c1 + s2 c2) / (s1 + s2) * (1 - exp(-(s1 + s2) L)). Float bound as in
// compositing_test.cpp.
TEST(Volumes, OverlappingVolumesAddExtinctionAndMixEmission) {
    Scene scene = headOnScene(32, 128, true);
    const glm::dvec3 red(1, 0, 0), blue(0, 0, 1);
    const double a1 = 0.01, a2 = 0.04;
    scene.volumes = {gelBox(red, a1), gelBox(blue, a2)};
    glm::dvec3 got(render(scene).at(16, 16));
    double s1 = extinction(a1), s2 = extinction(a2);
    glm::dvec3 expected = (s1 * red + s2 * blue) / (s1 + s2) * (1.0 - std::exp(-(s1 + s2) * kBoxSize));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 2e-4);
}

// Each volume is sampled with its own transform: a second box moved half its
// size along x covers only half of the first.
TEST(Volumes, EachVolumeKeepsItsOwnTransform) {
    Scene scene = headOnScene(64, 64, true);
    Volume moved = gelBox({0, 1, 0}, 0.05);
    moved.transform[3].x = 32.0;
    scene.volumes = {gelBox({1, 0, 0}, 0.05), moved};
    Image image = render(scene);
    // Pixel 16 is at x = 32 - 40 + 16.5 * 1.25 = 12.6 mm (first box only);
    // pixel 48 at 52.6 mm (both boxes).
    EXPECT_LT(image.at(16, 32).g, 1e-4);
    EXPECT_GT(image.at(48, 32).g, 0.3);
    EXPECT_GT(image.at(48, 32).r, 0.3);
}

// The same scene placed 1e5 mm from the origin (DICOM patient space) gives the
// same image: all GPU positions are relative to the eye.
TEST(Volumes, FarFromTheOriginNothingIsLost) {
    auto build = [](double offset) {
        Scene scene = headOnScene(48, 64, false);
        scene.volumes.push_back(gelBox({0.9, 0.6, 0.3}, 0.02));
        scene.meshes.push_back(flatSquare(20.0, 30.0, {0.2f, 0.4f, 1.0f, 0.5f}));
        glm::dvec3 shift(offset, -offset, offset);
        scene.volumes[0].transform[3] += glm::dvec4(shift, 0.0);
        scene.meshes[0].transform[3] += glm::dvec4(shift, 0.0);
        scene.camera.eye += shift;
        scene.camera.center += shift;
        return render(scene);
    };
    Image near = build(0.0), far = build(1e5);
    double worst = 0;
    for (size_t i = 0; i < near.pixels.size(); ++i)
        worst = std::max(worst, double(glm::length(near.pixels[i] - far.pixels[i])));
    EXPECT_LT(worst, 1.0 / 255);
}

// The slice shader of one volume takes the transfer colour as it is; with more
// volumes it mixes sum(sigma_i c_i) / sum(sigma_i) (slice_shader.cpp). The same
// noise volume once, and twice at half its opacity scale (the extinctions add
// to the same sigma, the halving is exact), so the two paths must give the same
// image up to float rounding: a few ulps (6e-8 each) of each slice's colour,
// carried through 96 blended slices, stays under 1e-5. Perspective, so the
// ray length through a slab varies over the image.
TEST(Volumes, OneVolumeColourAsMixingTwoHalves) {
    Scene scene = headOnScene(48, 96, false);
    Volume noise;
    ProceduralVolume d;
    d.shape = VolumeShape::Noise;
    d.dims = glm::ivec3(32);
    d.spacing = glm::dvec3(kBoxSize / 32.0);
    d.featureSize = 6.0;
    generateVolume(d, noise);
    noise.transfer.points = {{0.0, glm::dvec4(0.2, 0.3, 0.9, 0.0)},
                             {0.4, glm::dvec4(0.9, 0.5, 0.2, 0.01)},
                             {1.0, glm::dvec4(1.0, 1.0, 0.6, 0.08)}};
    scene.volumes = {noise};
    Image one = render(scene);
    noise.opacityScale = 0.5;
    scene.volumes = {noise, noise};
    Image two = render(scene);
    double largest = 0.0, brightest = 0.0;
    for (size_t i = 0; i < one.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            largest = std::max(largest, std::abs(double(one.pixels[i][c]) - double(two.pixels[i][c])));
            brightest = std::max(brightest, double(one.pixels[i][c]));
        }
    EXPECT_GT(brightest, 0.05);  // the volume is seen
    EXPECT_LT(largest, 1e-5);
}
