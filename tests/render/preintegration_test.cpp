// Pre-integrated transfer functions in the GL path and the slab reference,
// against closed forms (preintegration_table_test.cpp derives them): a linear
// ramp of scalar through one slab, and a homogeneous gel, which
// pre-integration must leave as it was.
#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "render/error_metrics.h"
#include "render/reference/reference_renderer.h"
#include "scene/procedural.h"
#include "scene/view_ray.h"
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

// The antiderivatives over the scalar s of sigma(s) and of sigma(s) blue(s)
// from 0: over [0, 40] a = s / 80 and blue = 2a, by H and K; above, sigma =
// ln 2, all blue.
double sigmaIntegral(double s) {
    return s <= 40.0 ? 80.0 * H(s / 80.0) : 80.0 * H(0.5) + (s - 40.0) * std::log(2.0);
}
double blueIntegral(double s) {
    return s <= 40.0 ? 160.0 * (K(1.0 - s / 80.0) - K(1.0)) : 160.0 * (K(0.5) - K(1.0)) + (s - 40.0) * std::log(2.0);
}

// The pre-integrated slab over the ramp along 64 mm cut into `substeps`
// equal ramps: ramp j runs between the scalars at depths 136 + 64 j / k,
// clamp(63.5 - 64 j / k, 0, 63) (the texture clamped at the outer voxel
// centres); each has the means of sigma and of sigma times blue over its
// scalars, opacity 1 - exp(-mean sigma 64 / k) and colour mean emission over
// mean sigma (red the rest), composited front to back over the background.
glm::dvec3 rampSlabOverBackground(int substeps) {
    auto scalarAt = [&](int j) { return std::clamp(63.5 - 64.0 * j / substeps, 0.0, 63.0); };
    glm::dvec3 color(0.0);
    double transmittance = 1.0;
    for (int j = 1; j <= substeps; ++j) {
        double front = scalarAt(j - 1), back = scalarAt(j);
        double sigma = (sigmaIntegral(front) - sigmaIntegral(back)) / (front - back);
        double blue = (blueIntegral(front) - blueIntegral(back)) / (front - back);
        double alpha = -std::expm1(-64.0 / substeps * sigma);
        color += transmittance * alpha * glm::dvec3((sigma - blue) / sigma, 0.0, blue / sigma);
        transmittance *= 1.0 - alpha;
    }
    return color + transmittance * kBackground;
}

// The largest channel difference over every pixel, or over those whose ray
// through the pixel centre leaves the box through its back face (z = 0).
double largestDifference(const Scene& scene, const Image& a, const Image& b, bool everyPixel) {
    double largest = 0.0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            Ray ray = pixelRay(scene.camera, a.width, a.height, x + 0.5, y + 0.5);
            glm::dvec3 back = ray.origin - ray.direction * (ray.origin.z / ray.direction.z);
            bool throughBack = back.x > 0 && back.x < kBoxSize && back.y > 0 && back.y < kBoxSize;
            if (!everyPixel && !throughBack) continue;
            for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(double(a.at(x, y)[c]) - b.at(x, y)[c]));
        }
    return largest;
}

// float32 in GL: the file's slices x 2^-22 + 1e-4 (hard_case_test.cpp).
double floatBound(const Scene& scene) { return scene.render.slices * std::ldexp(1.0, -22) + 1e-4; }

}  // namespace

// Without pre-integration the one slice samples the scalar 31.5 at its plane
// and takes it as homogeneous: 0.076 off in red and in blue (the same sums).
// Cut into 1, 2, 3 and 4 ramps (3: the plane is no ramp's end); the ramps'
// scalars are the ramp's own values (voxel midpoints, exact in the filter).
TEST(Preintegration, ARampThroughOneSlabIsTheIntegralOverTheRamp) {
    for (int substeps : {1, 2, 3, 4}) {
        const glm::dvec3 expected = rampSlabOverBackground(substeps);
        Scene scene = rampScene(true);
        scene.render.preintegrationSubsteps = substeps;
        Image gl = render(scene);
        ReferenceOptions slab;
        slab.mode = ReferenceMode::Slab;
        Image reference = renderReference(scene, slab);
        // The middle 4 x 4 pixels see the box head-on (80 mm over 16 pixels).
        for (int y = 6; y < 10; ++y)
            for (int x = 6; x < 10; ++x)
                for (int c = 0; c < 3; ++c) {
                    EXPECT_NEAR(gl.at(x, y)[c], expected[c], floatBound(scene))
                        << substeps << " ramps, " << x << " " << y << " channel " << c;
                    // Double, stored as float.
                    EXPECT_NEAR(reference.at(x, y)[c], expected[c], 1e-6)
                        << substeps << " ramps, " << x << " " << y << " channel " << c;
                }
    }
}

// A homogeneous gel with a translucent quad inside, corrected, in perspective:
// every share's ramps (1, 2 or 5 of them) read one scalar at their ends, so
// the table gives the transfer function's own values (in float), the ramps
// composite as one homogeneous piece (Beer-Lambert), and the image is the one
// without pre-integration, in GL within float and in the slab reference within the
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
        for (int substeps : {1, 2, 5}) {
            scene.render.preintegrationSubsteps = substeps;
            // One ramp is present where the unintegrated sample is (its middle
            // is the plane): every pixel. More: the pixels whose rays leave
            // through the back face, not across a side face inside a share.
            bool everyPixel = substeps == 1;
            EXPECT_LE(largestDifference(scene, plain, render(scene), everyPixel), floatBound(scene)) << z << ", " << substeps;
            EXPECT_LE(largestDifference(scene, plainReference, renderReference(scene, slab), everyPixel), 1e-6)
                << z << ", " << substeps;
        }
    }
}

// The head CT's case in small: a skull-like shell of bone (3 voxels of
// 1.5 mm, so each surface is a one-voxel ramp of the trilinear field) under
// the head CT's bone transfer function (sample_data/scenes/prosthesis_fit.json
// above 0 HU), in slabs of 4 mm as 64 slices make on the head CT, against the
// exact reference. Two ramps per share (three scalars over more than two
// voxels) miss the shell's profile; eight (a third of a voxel each) follow it
// and meet the target of at most 1% of pixels over 4/255.
TEST(Preintegration, RampsPerShareFollowTheDataOnAShellOfBone) {
    Scene scene = headOnScene(48, 16, false);
    ProceduralVolume shell;
    shell.shape = VolumeShape::Shell;
    shell.dims = glm::ivec3(42);
    shell.spacing = glm::dvec3(1.5);
    shell.radius = 28.0;
    shell.thickness = 4.5;
    shell.value = 1600.0;
    Volume bone;
    generateVolume(shell, bone);
    bone.name = "shell";
    bone.transfer.points = {{0.0, glm::dvec4(0.85, 0.55, 0.45, 0.0)},  {200.0, glm::dvec4(0.9, 0.8, 0.7, 0.0)},
                            {350.0, glm::dvec4(0.95, 0.85, 0.7, 0.03)}, {800.0, glm::dvec4(1.0, 0.95, 0.85, 0.15)},
                            {1600.0, glm::dvec4(1.0, 1.0, 1.0, 0.5)}};
    scene.volumes.push_back(bone);
    scene.render.preintegration = true;
    const Image exact = renderReference(scene, ReferenceOptions{});
    std::map<int, ErrorMetrics> error;
    for (int substeps : {2, 8}) {
        scene.render.preintegrationSubsteps = substeps;
        error[substeps] = compareImages(render(scene), exact);
        ::testing::Test::RecordProperty("share_over_4_with_" + std::to_string(substeps), std::to_string(error[substeps].shareOver4));
    }
    EXPECT_GT(error[2].shareOver4, 0.05) << "the shell no longer tells the ramps apart";
    EXPECT_LE(error[8].shareOver4, 0.01);
    EXPECT_LT(error[8].rmse, 0.5 * error[2].rmse);
}

// A share across the box's side face: a homogeneous gel in perspective, whose
// rays at the image's edges leave through the side faces, against the exact
// reference (exact here: the medium is homogeneous). Each ramp is present
// where its middle is inside, and the proxy reaches half a slab beyond the
// box, so a ray's length in the medium is right to within half a ramp (only
// the exit can fall inside a share; the front face is the first share's
// front): the colour to within sigma (ramp / 2) |colour - background|, the
// ramp a share's ray length over k (at most the spacing over the cosine of
// the corner's ray). Presence at the plane alone, or no proxy beyond the box,
// errs by up to half a share (faint gel: 48 mm of it in front of the side
// faces' shares leave 62% of the light, so such an error shows).
TEST(Preintegration, ASharePartlyOutsideTheBoxTakesThePartInside) {
    Scene scene = headOnScene(32, 8, false);
    scene.background = kBackground;
    const glm::dvec3 gel(0.3, 0.5, 0.9);
    scene.volumes.push_back(gelBox(gel, 0.01));
    scene.render.preintegration = true;
    const Image exact = renderReference(scene, ReferenceOptions{});
    const double halfHeight = std::tan(glm::radians(0.5 * scene.camera.fovDegrees));
    const double perDepth = std::sqrt(1.0 + 2.0 * halfHeight * halfHeight);  // the corner ray's length per unit depth
    const double spacing = kBoxSize / scene.render.slices;
    for (int substeps : {4, 8}) {
        scene.render.preintegrationSubsteps = substeps;
        double bound = extinction(0.01) * 0.5 * spacing * perDepth / substeps * (gel.b - kBackground.b) + floatBound(scene);
        EXPECT_LE(compareImages(render(scene), exact).maxAbs, bound) << substeps;
    }
}
