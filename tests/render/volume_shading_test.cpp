// Gradient shading (scene/volume_shading.h) in the GL path and both references
// on an analytic volume whose gradient is known: a cone of scalar,
// s = 1 - r / R, whose gradient is -r_hat / R everywhere but at its apex, so
// the normal -gradient / |gradient| is r_hat, the outward radius. The transfer
// function is clear below s = 0 and of one colour and opacity above
// s = kEdge: a homogeneous ball of radius R. Seen orthographically down -z
// through its centre, the front half faces the headlight (n.l = 1) and the
// back half faces away (n.l = -1, ambient only): closed forms.
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "edit/document.h"
#include "edit/scene_commands.h"
#include "render/reference/reference_renderer.h"
#include "render/renderer_update.h"
#include "render/slice_shader.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

constexpr int kDims = 65;         // odd: the apex on a voxel centre (index 32)
constexpr double kRadius = 24.0;  // voxels of 1 mm
constexpr double kEdge = 1e-3;    // the opacity rises over s in [0, kEdge]: a shell of kEdge R mm
constexpr int kPixels = 33;       // odd: the centre pixel's ray through the apex
const glm::dvec3 kColor(0.8, 0.5, 0.3), kBackground(0.1, 0.1, 0.1);
const double kAlpha = 0.05;  // opacity of 1 mm

Volume cone() {
    Volume volume;
    volume.name = "cone";
    volume.dims = glm::ivec3(kDims);
    volume.voxels.allocate(ScalarType::Float32, size_t(kDims) * kDims * kDims);
    volume.indexToLocal = indexToLocalFromSpacing(glm::dvec3(1.0));
    const glm::dvec3 apex(kDims / 2);
    for (int z = 0; z < kDims; ++z)
        for (int y = 0; y < kDims; ++y)
            for (int x = 0; x < kDims; ++x)
                volume.voxels.set((size_t(z) * kDims + y) * kDims + x,
                                  float(1.0 - glm::length(glm::dvec3(x, y, z) - apex) / kRadius));
    volume.transfer.points = {{0.0, glm::dvec4(kColor, 0.0)}, {kEdge, glm::dvec4(kColor, kAlpha)},
                              {1.0, glm::dvec4(kColor, kAlpha)}};
    return volume;
}

VolumeShading terms(double diffuse) { return {true, 0.2, diffuse, 0.25, 8.0}; }

// Orthographic, head-on, 2 mm pixels: the centre pixel (16, 16) looks down
// the z axis through the apex at (32.5, 32.5, 32.5) mm.
Scene coneScene(int slices, const VolumeShading& shading) {
    Scene scene;
    scene.camera.eye = {32.5, 32.5, 200.0};
    scene.camera.center = {32.5, 32.5, 0.0};
    scene.camera.up = {0, 1, 0};
    scene.camera.projection = Projection::Orthographic;
    scene.camera.orthoHeight = 2.0 * kPixels;
    scene.render.width = scene.render.height = kPixels;
    scene.render.slices = slices;
    scene.render.msaa = 1;
    scene.render.attenuationCorrection = false;
    scene.background = kBackground;
    scene.volumes.push_back(cone());
    scene.volumes[0].shading = shading;
    return scene;
}

double H(double a) { return (1 - a) * std::log1p(-a) + a; }

// Transmittance through one half of the ball along the axis: R (1 - kEdge)
// of sigma, and the shell, where the opacity of 1 mm rises linearly to
// kAlpha over kEdge R mm: mean extinction H(kAlpha) / kAlpha.
double halfTransmittance() {
    double sigma = extinction(kAlpha);
    return std::exp(-sigma * kRadius * (1 - kEdge) - kEdge * kRadius * H(kAlpha) / kAlpha);
}

// The centre pixel: the front half emits rgb (a + d) + s (clamped to 1), the back half rgb a.
glm::dvec3 centreClosedForm(const VolumeShading& s) {
    double t = halfTransmittance();
    glm::dvec3 front = glm::min(kColor * (s.ambient + s.diffuse) + s.specular, glm::dvec3(1.0));
    glm::dvec3 back = glm::min(kColor * s.ambient, glm::dvec3(1.0));
    return front * (1 - t) + t * back * (1 - t) + t * t * kBackground;
}

// Less, near the apex: its voxel's central difference is 0, so its stored
// normal and weight are 0 (scene/shading_normals.h), and its neighbours' a
// unit normal along the axis at full weight. Along the centre ray the weight
// rises linearly over the last voxel (1 mm) on each side, W = d, the normal
// staying on the axis; the emission there is lit - (1 - W) (lit - rgb). With
// T the transmittance to the apex (halfTransmittance) and sigma homogeneous,
// the colour lost on the side of `lit` is
//   T sigma (lit - rgb) int_0^1 exp(+-sigma d) (1 - d) dd
//   = T sigma (lit - rgb) (exp(a) - 1 - a) / a^2,  a = +sigma in front, -sigma behind.
double fadeIntegral(double a) { return (std::expm1(a) - a) / (a * a); }
glm::dvec3 apexFade(const glm::dvec3& front, const glm::dvec3& back) {
    const double sigma = extinction(kAlpha), t = halfTransmittance();
    return t * sigma * ((front - kColor) * fadeIntegral(sigma) + (back - kColor) * fadeIntegral(-sigma));
}

Image exactReference(const Scene& scene) {
    ReferenceOptions options;
    options.mode = ReferenceMode::Exact;
    return renderReference(scene, options);
}

}  // namespace

// The exact reference at the centre pixel against the closed form, the
// apex's fade included. What it leaves out: the integration's tolerance
// (1.25e-4 of optical depth per step, far less summed over the few steps the
// homogeneous ball needs). Bound 5e-4.
TEST(VolumeShading, ExactReferenceMatchesTheClosedFormAtTheCentre) {
    const VolumeShading shading = terms(0.5);
    glm::dvec3 got(exactReference(coneScene(64, shading)).at(kPixels / 2, kPixels / 2));
    const glm::dvec3 front = kColor * (shading.ambient + shading.diffuse) + shading.specular;
    glm::dvec3 expected = centreClosedForm(shading) - apexFade(front, kColor * shading.ambient);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 5e-4) << "channel " << c;
    std::printf("exact - closed form: %.2e %.2e %.2e\n", got.x - expected.x, got.y - expected.y, got.z - expected.z);
    // Unshaded, the same pixel is rgb over both halves: shading changed it.
    glm::dvec3 unshaded(exactReference(coneScene(64, VolumeShading{})).at(kPixels / 2, kPixels / 2));
    EXPECT_GT(glm::length(got - unshaded), 0.05);
}

// The lit side brighter by the diffuse term: with the diffuse term d against
// none, the centre pixel gains rgb d (1 - T), less the apex's fade on the lit
// side (apexFade with lit - rgb = rgb d in front, 0 behind: the back half,
// n.l = -1, gains nothing). A flipped gradient would light the back half
// instead: about rgb d T (1 - T), 0.29 of it. In GL the ball's front edge
// falls between slices: the front half is n slabs of spacing D with
// |n D - R| <= D, so the gain is off by at most rgb d T (exp(sigma D) - 1);
// the fade's ramp is summed slice by slice: a sum of samples D apart of
// sigma T (1 - W) rgb d, whose variation is 2 sigma T rgb d (up over the
// ramp, down at the apex), is off by at most that times D; plus float
// (slices x 2^-22 + 1e-4, hard_case_test.cpp).
TEST(VolumeShading, TheLitSideGainsTheDiffuseTermsClosedForm) {
    const int slices = 256;
    const double d = 0.5;
    Scene lit = coneScene(slices, terms(d)), unlit = coneScene(slices, terms(0.0));
    const double t = halfTransmittance();
    // The volume's depth range over the slices: 65 mm along z.
    const double spacing = 65.0 / slices;
    Image litImage = render(lit), unlitImage = render(unlit);
    Image litExact = exactReference(lit), unlitExact = exactReference(unlit);
    const int centre = kPixels / 2;
    const glm::dvec3 fade = apexFade(kColor + kColor * d, kColor);
    for (int c = 0; c < 3; ++c) {
        double expected = kColor[c] * d * (1 - t) - fade[c];
        double bound = kColor[c] * d * t * std::expm1(extinction(kAlpha) * spacing) +
                       2 * extinction(kAlpha) * t * kColor[c] * d * spacing + slices * std::ldexp(1.0, -22) + 1e-4;
        EXPECT_NEAR(litImage.at(centre, centre)[c] - unlitImage.at(centre, centre)[c], expected, bound) << "channel " << c;
        EXPECT_NEAR(litExact.at(centre, centre)[c] - unlitExact.at(centre, centre)[c], expected, 5e-4) << "channel " << c;
        std::printf("channel %d: gain %.5f, GL %.5f (bound %.1e), exact %.5f\n", c, expected,
                    litImage.at(centre, centre)[c] - unlitImage.at(centre, centre)[c], bound,
                    litExact.at(centre, centre)[c] - unlitExact.at(centre, centre)[c]);
    }
}

namespace {

// The cone rotated 35 degrees about its centre, its voxels anisotropic,
// seen in perspective: the normal's way to eye space (the inverse transpose
// of the placement, not the placement) and the headlight's direction per
// pixel matter.
Scene turnedCone(int slices, const VolumeShading& shading) {
    Scene turned = coneScene(slices, shading);
    Volume& volume = turned.volumes[0];
    const glm::dvec3 spacing(1.2, 1.0, 0.8);
    volume.indexToLocal = indexToLocalFromSpacing(spacing);
    glm::dmat4 about = glm::translate(glm::dmat4(1.0), glm::dvec3(32.5));
    about = glm::rotate(about, glm::radians(35.0), glm::normalize(glm::dvec3(1.0, 1.0, 0.0)));
    volume.transform = glm::translate(about, -32.5 * spacing);
    turned.camera.projection = Projection::Perspective;
    turned.camera.fovDegrees = 30.0;
    return turned;
}

double worstChannelError(const Image& a, const Image& b, bool skipApex) {
    double worst = 0.0;
    for (int y = 0; y < kPixels; ++y)
        for (int x = 0; x < kPixels; ++x) {
            if (skipApex && std::abs(x - kPixels / 2) <= 2 && std::abs(y - kPixels / 2) <= 2) continue;
            for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(a.at(x, y)[c] - b.at(x, y)[c])));
        }
    return worst;
}

Image slabReference(const Scene& scene) {
    ReferenceOptions options;
    options.mode = ReferenceMode::Slab;
    return renderReference(scene, options);
}

}  // namespace

// GL against the slab reference where every voxel stores the same normal
// bytes (s = -z over 33^3 voxels: g = (0, 0, -1), half of it at the two z
// faces, both above the saturation, 1e-2 of the span 32, so every voxel
// stores (128, 128, 255, 255)): any filter of equal texels returns them
// exactly, and the references read the very bytes, so what differs is float
// against double alone (slices x 2^-22 + 1e-4, hard_case_test.cpp). The
// transfer function is one colour and opacity over the span: a homogeneous
// box. Head-on orthographic (n.l = 1 everywhere), and placed by a rotation
// after a shear (x += z / 2) with anisotropic voxels, in perspective: the
// normal is the shear's inverse transpose of the local z (the shear itself
// would tilt it by 27 degrees) and n.l changes from pixel to pixel.
TEST(VolumeShading, GlMatchesTheSlabReferenceWhereTheNormalIsUniform) {
    constexpr int n = 33;
    Scene headOn = coneScene(128, terms(0.6));
    headOn.camera.eye = {16.5, 16.5, 200.0};
    headOn.camera.center = {16.5, 16.5, 0.0};
    Volume& ramp = headOn.volumes[0];
    ramp.dims = glm::ivec3(n);
    ramp.voxels.allocate(ScalarType::Float32, size_t(n) * n * n);
    for (int z = 0; z < n; ++z)
        for (int i = 0; i < n * n; ++i) ramp.voxels.set(size_t(z) * n * n + i, float(-z));
    ramp.transfer.points = {{-32.0, glm::dvec4(kColor, kAlpha)}, {0.0, glm::dvec4(kColor, kAlpha)}};
    Scene placed = headOn;
    const glm::dvec3 spacing(1.2, 1.0, 0.8);
    placed.volumes[0].indexToLocal = indexToLocalFromSpacing(spacing);
    glm::dmat4 shear(1.0);
    shear[2][0] = 0.5;  // x += z / 2
    glm::dmat4 about = glm::translate(glm::dmat4(1.0), glm::dvec3(16.5));
    about = glm::rotate(about, glm::radians(35.0), glm::normalize(glm::dvec3(1.0, 1.0, 0.0)));
    placed.volumes[0].transform = about * shear * glm::translate(glm::dmat4(1.0), -16.5 * spacing);
    placed.camera.projection = Projection::Perspective;
    placed.camera.fovDegrees = 30.0;
    for (const Scene& scene : {headOn, placed}) {
        const double bound = scene.render.slices * std::ldexp(1.0, -22) + 1e-4;
        double worst = worstChannelError(render(scene), slabReference(scene), false);
        EXPECT_LT(worst, bound);
        std::printf("uniform normal, GL against the slab reference: at most %.2e (bound %.1e)\n", worst, bound);
    }
}

// On the cone the normals turn from voxel to voxel and llvmpipe's filter
// works on the bytes in 8-bit arithmetic (8-bit weights and a rounded 8-bit
// result, lp_bld_sample_aos): its normal is off by at most a byte per
// component against the references' exact trilinear sample, 2 sqrt(3) / 127
// in direction over |N|. Away from the apex (rays 3 voxels or more from it:
// the 5 x 5 central pixels are left out) the 8 normals of a cell lie within
// 0.33 rad of their mean, so |N| >= 0.9. n.l then moves by at most that
// times the placement's anisotropy (1.5) and the colour by
// rgb d + specular shininess per unit of n.l; the pixel by no more than its
// worst sample. A loose bound (the bytes' errors average out along a ray):
// the tight check of the model is the uniform normal above; this one would
// catch a flipped normal or the headlight in the wrong space (0.36 off).
TEST(VolumeShading, GlMatchesTheSlabReferenceOnTheCone) {
    const VolumeShading shading = terms(0.6);
    const double perFacing = kColor.x * shading.diffuse + shading.specular * shading.shininess;
    const double bound = perFacing * 1.5 * 2 * std::sqrt(3.0) / 127 / 0.9;
    for (const Scene& scene : {coneScene(128, shading), turnedCone(128, shading)}) {
        double worst = worstChannelError(render(scene), slabReference(scene), true);
        EXPECT_LT(worst, bound);
        std::printf("cone, GL against the slab reference: at most %.2e (bound %.1e)\n", worst, bound);
    }
}

// Off, the volume renders to the very bytes it did before shading existed,
// whatever terms it holds: the same generated code, so the same image.
TEST(VolumeShading, OffIsTheUnshadedImageByteForByte) {
    Scene plain = coneScene(64, VolumeShading{});
    VolumeShading off = terms(0.9);
    off.enabled = false;
    Scene offScene = coneScene(64, off);
    EXPECT_TRUE(sameBytes(render(plain), render(offScene)));
    EXPECT_EQ(sliceShaderPrelude({3}, false, {false}), sliceShaderPrelude({3}));
    EXPECT_EQ(polygonShaderPrelude({3}, false, {false}), polygonShaderPrelude({3}));
    EXPECT_NE(sliceShaderPrelude({3}, false, {true}), sliceShaderPrelude({3}));
    // On, it differs.
    EXPECT_FALSE(sameBytes(render(plain), render(coneScene(64, terms(0.9)))));
}

// Shading edited through the document: on (new code), its terms (uniforms),
// off again; after each update the frame is a fresh renderer's of the edited
// scene, and each edit changed it.
TEST(VolumeShading, EditsReachTheRendererThroughItsChangeFlag) {
    Document document(coneScene(32, VolumeShading{}));
    render(document.scene());  // makes the shared context current
    SlabRenderer renderer;
    RendererUpdate update;
    update.apply(renderer, document.scene(), document.changes());
    document.clearChanges();
    const ObjectId cone = document.scene().volumes[0].id;
    Image before = render(document.scene());
    VolumeShading off = terms(0.3);
    off.enabled = false;
    for (const VolumeShading& shading : {terms(0.3), terms(0.7), off}) {
        ASSERT_TRUE(document.execute(std::make_unique<SetVolumeShading>(cone, shading)));
        update.apply(renderer, document.scene(), document.changes());
        document.clearChanges();
        renderer.render(document.scene());
        Image kept;
        renderer.readImage(kept);
        Image fresh = render(document.scene());
        EXPECT_TRUE(sameBytes(kept, fresh));
        EXPECT_FALSE(sameBytes(fresh, before));
        before = fresh;
    }
}
