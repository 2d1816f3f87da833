// Pre-integrated transfer functions in the GL path and the slab reference,
// against closed forms (preintegration_table_test.cpp derives them): a linear
// ramp of scalar through one slab, and a homogeneous gel, which
// pre-integration must leave as it was.
#include <cmath>

#include <gtest/gtest.h>

#include "render/error_metrics.h"
#include "render/reference/reference_renderer.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

double H(double a) { return (1 - a) * std::log1p(-a) + a; }
double K(double b) { return b * std::log(b) - b - 0.5 * b * b * std::log(b) + 0.25 * b * b; }

const glm::dvec3 kBackground(0.1, 0.1, 0.1);

// The box's scalar is its voxel's z index, 0 at the back (depth 200) to 63 at
// the front (depth 136); red fading to blue while the opacity of 1 mm rises
// from 0 to 0.5 over [0, 40], then constant. One slice: its share is the whole
// box, and its ends read the scalars 63 and 0 (the outer voxel centres, the
// texture clamped at its edge).
Scene rampScene(bool orthographic) {
    Scene scene = headOnScene(16, 1, orthographic);
    scene.background = kBackground;
    scene.render.preintegration = true;
    Volume ramp = gelBox(glm::dvec3(1.0), 0.1);
    for (int z = 0; z < ramp.dims.z; ++z)
        for (int y = 0; y < ramp.dims.y; ++y)
            for (int x = 0; x < ramp.dims.x; ++x)
                ramp.voxels.set((static_cast<size_t>(z) * ramp.dims.y + y) * ramp.dims.x + x, static_cast<float>(z));
    ramp.transfer.points = {{0.0, glm::dvec4(1, 0, 0, 0)}, {40.0, glm::dvec4(0, 0, 1, 0.5)}};
    scene.volumes.push_back(ramp);
    return scene;
}

// The pre-integrated slab over the ramp 0..63 along 64 mm: the means of sigma
// and of sigma times blue over [0, 40] (a = s / 80, blue = 2a) by the
// antiderivatives H and K, plus 23 of sigma = ln 2, all blue; opacity
// 1 - exp(-64 mean sigma), colour the mean emission over the mean sigma.
glm::dvec3 rampSlabOverBackground() {
    double sigma = (80.0 * (H(0.5) - H(0.0)) + 23.0 * std::log(2.0)) / 63.0;
    double blue = (160.0 * (K(0.5) - K(1.0)) + 23.0 * std::log(2.0)) / 63.0;
    double alpha = -std::expm1(-64.0 * sigma);
    return glm::dvec3((sigma - blue) / sigma, 0.0, blue / sigma) * alpha + (1.0 - alpha) * kBackground;
}

// float32 in GL: the file's slices x 2^-22 + 1e-4 (hard_case_test.cpp).
double floatBound(const Scene& scene) { return scene.render.slices * std::ldexp(1.0, -22) + 1e-4; }

}  // namespace

// Without pre-integration the one slice samples the scalar 31.5 at its plane
// and takes it as homogeneous: 0.076 off in red and in blue (the same sums).
TEST(Preintegration, ARampThroughOneSlabIsTheIntegralOverTheRamp) {
    const glm::dvec3 expected = rampSlabOverBackground();
    Scene scene = rampScene(true);
    Image gl = render(scene);
    ReferenceOptions slab;
    slab.mode = ReferenceMode::Slab;
    Image reference = renderReference(scene, slab);
    // The middle 4 x 4 pixels see the box head-on (80 mm over 16 pixels).
    for (int y = 6; y < 10; ++y)
        for (int x = 6; x < 10; ++x)
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(gl.at(x, y)[c], expected[c], floatBound(scene)) << x << " " << y << " channel " << c;
                // Double, stored as float.
                EXPECT_NEAR(reference.at(x, y)[c], expected[c], 1e-6) << x << " " << y << " channel " << c;
            }
}

// A homogeneous gel with a translucent quad inside, corrected, in perspective:
// every share's ends read one scalar, so the table gives the transfer
// function's own values (in float) and the image is the one without
// pre-integration, in GL within float and in the slab reference within the
// table's float entries (2^-24 relative in sigma, times an optical depth of at
// most 64 mm of 0.02 per mm: 1e-7, to 1e-6 with the colour).
TEST(Preintegration, AHomogeneousGelIsUnchanged) {
    for (double z : {30.3, 31.9, 33.0, 36.0}) {  // in front of the far slice (3), behind the near one (33)
        Scene scene = headOnScene(16, 16, false);
        scene.render.attenuationCorrection = true;
        scene.background = kBackground;
        scene.volumes.push_back(gelBox(glm::dvec3(0.3, 0.5, 0.9), 0.02));
        scene.meshes.push_back(flatSquare(z, 40.0, glm::vec4(1.0f, 0.6f, 0.1f, 0.5f)));
        Image plain = render(scene);
        ReferenceOptions slab;
        slab.mode = ReferenceMode::Slab;
        Image plainReference = renderReference(scene, slab);
        scene.render.preintegration = true;
        EXPECT_LE(compareImages(plain, render(scene)).maxAbs, floatBound(scene)) << z;
        EXPECT_LE(compareImages(plainReference, renderReference(scene, slab)).maxAbs, 1e-6) << z;
    }
}
