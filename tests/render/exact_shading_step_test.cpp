// The exact reference's step halving for shaded volumes
// (render/reference/exact_volume_integration.cpp, integrateStep): with
// shading on, a step is also halved while the trapezoid and midpoint
// integrals of the emission disagree by more than the tolerance, since the
// shaded colour no longer follows the extinction.
//
// The case isolates that rule: a slab of constant opacity whose transfer
// function has one colour throughout (so neither the extinction rule nor the
// scalar rule ever halves), and whose scalar is a tent along z with its apex
// between two voxel centres, s = 1 - |z - 4.5| per voxel (10 voxels deep).
// Every stored normal (scene/shading_normals.h) is then +z in front of the
// apex (facing the headlight: lit) or -z behind it (ambient only), each at
// full weight (|g| = 0.5 per voxel, far above the floor and the saturation);
// the trilinear normal between the two centres beside the apex, 2z - 9 along
// z, changes sign at z = 4.5, so the normalised normal, and the emitted
// colour, jump there (the shaded model interpolates normals, not colours).
//
// Closed form along each ray (orthographic, down -z, 10 mm of medium of
// extinction sigma, the jump 5 mm in): front = lit over the first half,
// back = rgb ambient over the second.
//
// The bound, from the halving rule: a step of length L whose end sample lies
// on the jump (or next to it) composites its back half with the mean of the two colours;
// it is halved until sigma |dC| L / 2 <= tol (tol = stepFraction x 1e-3, the
// midpoint against the trapezoid), which leaves an error of
// T sigma |dC| L / 4 <= T tol / 2 on each side of the jump: T tol in all,
// with T = exp(-sigma 5 mm) the transmittance at the jump. Twice that is
// allowed, as the jump may fall inside a leaf rather than at its end (the
// midpoint then sees one colour, the trapezoid both). Without the emission rule the reference errs by
// 1.35e-3 here (tried), 14 times the bound.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "render/reference/reference_renderer.h"
#include "scene/transfer_function.h"

using namespace dovetail;

namespace {

constexpr int kSide = 8, kDepth = 10;  // voxels of 1 mm; the apex between indices 4 and 5, 5 mm in
constexpr double kApex = 4.5;
constexpr double kAlpha = 0.18;      // opacity of 1 mm: sigma = 0.198 per mm
const glm::dvec3 kColor(0.8, 0.5, 0.3);
const glm::dvec3 kBackground(0.05, 0.05, 0.05);
// Lit (n.l = 1) darker than the unshaded colour in every channel, so the
// errors at the two sides of the jump add rather than cancel.
const VolumeShading kTerms{true, 0.2, 0.3, 0.05, 8.0};

Scene tentScene() {
    Volume volume;
    volume.name = "tent";
    volume.dims = glm::ivec3(kSide, kSide, kDepth);
    volume.voxels.allocate(ScalarType::Float32, size_t(kSide) * kSide * kDepth);
    volume.indexToLocal = indexToLocalFromSpacing(glm::dvec3(1.0));
    for (int z = 0; z < kDepth; ++z)
        for (int y = 0; y < kSide; ++y)
            for (int x = 0; x < kSide; ++x)
                volume.voxels.set((size_t(z) * kSide + y) * kSide + x, float(1 - std::abs(z - kApex)));
    const glm::dvec4 rgba(kColor, kAlpha);
    volume.transfer.points = {{0.0, rgba}, {1.0, rgba}};
    volume.shading = kTerms;

    Scene scene;
    scene.camera.eye = {kSide / 2.0, kSide / 2.0, 100.0};
    scene.camera.center = {kSide / 2.0, kSide / 2.0, 0.0};
    scene.camera.up = {0, 1, 0};
    scene.camera.projection = Projection::Orthographic;
    scene.camera.orthoHeight = kSide;  // 4 x 4 pixels of 2 mm, every ray through the slab's face
    scene.render.width = scene.render.height = 4;
    scene.render.msaa = 1;
    scene.background = kBackground;
    scene.volumes.push_back(volume);
    return scene;
}

struct ClosedForm {
    glm::dvec3 color;
    double transmittanceAtJump;
};

ClosedForm closedForm() {
    const double sigma = extinctionFromOpacity(kAlpha, 1.0);
    const double half = kDepth / 2.0;  // mm on each side of the jump
    const double t = std::exp(-sigma * half);
    const glm::dvec3 lit = kColor * (kTerms.ambient + kTerms.diffuse) + kTerms.specular;
    const glm::dvec3 back = kColor * kTerms.ambient;
    glm::dvec3 color = lit * (1 - t) + t * back * (1 - t) + t * t * kBackground;
    return {color, t};
}

}  // namespace

TEST(ExactReferenceShading, HalvesTheStepWhereTheShadedEmissionJumps) {
    const ClosedForm expected = closedForm();
    ReferenceOptions options;
    options.mode = ReferenceMode::Exact;
    const double tolerance = options.stepFraction * 1e-3;  // opticalDepthStep_ (exact_volume_integration.h)
    const double bound = 2 * expected.transmittanceAtJump * tolerance + 1e-6;  // 1e-6: the image's float
    Image image = renderReference(tentScene(), options);
    double worst = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(image.at(x, y)[c], expected.color[c], bound) << "pixel " << x << ", " << y << " channel " << c;
                worst = std::max(worst, std::abs(image.at(x, y)[c] - expected.color[c]));
            }
    std::printf("exact reference against the closed form: at most %.2e (bound %.2e)\n", worst, bound);
}

// The set-up, and that shading is what moves the pixel: unshaded, the same
// slab is Beer-Lambert of one colour over 9 mm (exact for a constant medium,
// to the image's float), more than 0.1 away from the shaded closed form.
TEST(ExactReferenceShading, UnshadedTheSlabIsBeerLambert) {
    Scene scene = tentScene();
    scene.volumes[0].shading.enabled = false;
    const double all = std::exp(-extinctionFromOpacity(kAlpha, 1.0) * kDepth);
    const glm::dvec3 unshaded = kColor * (1 - all) + all * kBackground;
    Image image = renderReference(scene, ReferenceOptions{});
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(image.at(1, 2)[c], unshaded[c], 1e-6) << "channel " << c;
    EXPECT_GT(glm::length(closedForm().color - unshaded), 0.1);
}
