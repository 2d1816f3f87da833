// Compositing against closed forms. Tolerances: for rays that enter and leave
// the box through its faces of constant depth the slices tile the ray exactly,
// so product of the slice transmittances equals exp(-sigma L) in exact
// arithmetic; what remains is float32 rounding, about N * 2^-24 for N slices
// composited (6e-5 for 1024), which the 2e-4 bound covers.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {
constexpr double kFloatBound = 2e-4;

glm::dvec3 pixel(const Image& image, int x, int y) { return glm::dvec3(image.at(x, y)); }

// Emission-absorption through a length L of constant medium over a background.
glm::dvec3 throughGel(const glm::dvec3& rgb, double sigma, double length, const glm::dvec3& behind) {
    double t = std::exp(-sigma * length);
    return rgb * (1.0 - t) + behind * t;
}

void expectNear(const glm::dvec3& got, const glm::dvec3& expected, double bound, const std::string& what) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], bound) << what << " channel " << c;
}
}  // namespace

TEST(Compositing, OpacityCorrectionMakesTheSliceCountIrrelevant) {
    const glm::dvec3 rgb(0.9, 0.5, 0.2), background(0.1, 0.2, 0.3);
    const double alpha = 0.02;
    for (bool orthographic : {true, false}) {
        std::vector<glm::dvec3> centres;
        for (int slices : {16, 64, 256, 1024}) {
            Scene scene = headOnScene(64, slices, orthographic);
            scene.background = background;
            scene.volumes.push_back(gelBox(rgb, alpha));
            Image image = render(scene);
            // Pixels near the axis see the box through its front and back faces.
            for (int y = 28; y < 36; y += 3)
                for (int x = 28; x < 36; x += 3) {
                    glm::dvec3 ray = glm::normalize(glm::dvec3(0, 0, -1));
                    double length = kBoxSize;
                    if (!orthographic) {
                        double half = std::tan(glm::radians(10.0));
                        glm::dvec3 direction((2.0 * (x + 0.5) / 64 - 1) * half, (1 - 2.0 * (y + 0.5) / 64) * half, -1);
                        length = kBoxSize * glm::length(direction);
                        (void)ray;
                    }
                    expectNear(pixel(image, x, y), throughGel(rgb, extinction(alpha), length, background),
                               kFloatBound, "slices " + std::to_string(slices));
                }
            centres.push_back(pixel(image, 32, 32));
        }
        for (const glm::dvec3& c : centres) expectNear(c, centres.front(), 1.0 / 255, "mutual");
    }
}

TEST(Compositing, AThousandFaintSlicesDoNotBand) {
    // Each slice adds about 6.4e-6: an 8-bit target would round every one to
    // zero and show the background (0), 1.6/255 away from the answer.
    Scene scene = headOnScene(32, 1000, true);
    const double alpha = 1e-4;
    scene.volumes.push_back(gelBox(glm::dvec3(1.0), alpha));
    Image image = render(scene);
    glm::dvec3 expected = throughGel(glm::dvec3(1.0), extinction(alpha), kBoxSize, glm::dvec3(0.0));
    ASSERT_GT(expected.r, 1.0 / 255);
    expectNear(pixel(image, 16, 16), expected, 1e-5, "faint");
}

TEST(Compositing, TwoPolygonsInOneSlabDifferByThePapersTerm) {
    // Quads at z = 32.1 and 32.3 (eye depth 167.9 and 167.7) share the slab
    // [167.5, 168.5); the 32 slices at depths below 167.7 lie in front of both.
    const glm::vec4 colorA(0.9f, 0.1f, 0.2f, 0.6f), colorB(0.1f, 0.8f, 0.3f, 0.5f);
    const double alpha = 0.01;
    auto renderOrder = [&](bool aFirst) {
        Scene scene = headOnScene(32, 64, true);
        scene.background = {0.2, 0.2, 0.2};
        scene.volumes.push_back(gelBox({0.3, 0.3, 0.9}, alpha));
        Mesh a = flatSquare(32.1, 40.0, colorA), b = flatSquare(32.3, 40.0, colorB);
        scene.meshes = aFirst ? std::vector<Mesh>{a, b} : std::vector<Mesh>{b, a};
        return render(scene);
    };
    Image ab = renderOrder(true), ba = renderOrder(false);
    double front = std::exp(-extinction(alpha) * 32.0);
    glm::dvec3 expected = front * double(colorA.a) * double(colorB.a) *
                          (glm::dvec3(colorB) - glm::dvec3(colorA));
    expectNear(pixel(ab, 16, 16) - pixel(ba, 16, 16), expected, 1e-5, "order difference");
    // Same colours: the order does not matter.
    EXPECT_GT(glm::length(expected), 0.05);
}

TEST(Compositing, AnOpaquePolygonHidesTheVolumeBehindIt) {
    // Opaque quad at z = 32 (depth 168, mid-slab): 32 slices lie in front of it.
    const glm::dvec3 gel(0.8, 0.8, 0.2);
    const glm::vec4 quad(0.1f, 0.3f, 0.9f, 1.0f);
    const double alpha = 0.03;
    Scene scene = headOnScene(32, 64, true);
    scene.volumes.push_back(gelBox(gel, alpha));
    scene.meshes.push_back(flatSquare(32.0, 40.0, quad));
    Image image = render(scene);
    glm::dvec3 expected = throughGel(gel, extinction(alpha), 32.0, glm::dvec3(quad));
    expectNear(pixel(image, 16, 16), expected, kFloatBound, "behind an opaque quad");
}

TEST(Compositing, CameraInsideTheVolume) {
    const glm::dvec3 rgb(0.4, 0.9, 0.6);
    const double alpha = 0.02;
    Scene scene = headOnScene(33, 256, false);
    scene.camera.eye = {32, 32, 40};  // inside the box, looking down -z at the wall z = 0
    scene.camera.center = {32, 32, 0};
    scene.camera.fovDegrees = 60.0;
    scene.volumes.push_back(gelBox(rgb, alpha));
    Image image = render(scene);
    // The near plane is a hundred-thousandth of the far plane (frame_view.cpp),
    // so the centre ray crosses 40 mm less a negligible 4e-4 mm of medium.
    glm::dvec3 expected = throughGel(rgb, extinction(alpha), 40.0, glm::dvec3(0.0));
    expectNear(pixel(image, 16, 16), expected, kFloatBound + extinction(alpha) * 1e-3, "inside");
    // And every pixel shows medium: none is left as bare background.
    for (const glm::vec4& p : image.pixels) ASSERT_GT(p.g, 0.3f);
}

TEST(Compositing, MultisampledEdgesMixThePolygonWithTheVolumeBehindIt) {
    // Per-sample depth: an edge pixel of an opaque quad is a coverage-weighted
    // mix of "quad seen through the gel" and "gel all the way", never of the
    // background (the paper's Fig. 7).
    const glm::dvec3 gel(0.9, 0.7, 0.1);
    const glm::vec4 quad(0.0f, 0.2f, 1.0f, 1.0f);
    Scene scene = headOnScene(64, 64, true);
    scene.render.msaa = 4;
    scene.volumes.push_back(gelBox(gel, 0.03));
    Mesh square = flatSquare(32.0, 30.0, quad);
    // Turned a little so its edges cut pixels at all fractions.
    square.transform = square.transform * glm::dmat4(glm::dmat3(std::cos(0.2), std::sin(0.2), 0,
                                                                -std::sin(0.2), std::cos(0.2), 0, 0, 0, 1));
    scene.meshes.push_back(square);
    Image image = render(scene);
    glm::dvec3 inner = pixel(image, 32, 32), outer = pixel(image, 32, 9);
    int edgePixels = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            glm::dvec3 p = pixel(image, x, y);
            // The box ends at x, y = 6.4 px: keep to rays through the box faces.
            if (x < 8 || y < 8 || x > 55 || y > 55) continue;
            double f = (p.b - outer.b) / (inner.b - outer.b);  // fraction of samples on the quad
            if (f < 0.05 || f > 0.95) continue;
            ++edgePixels;
            glm::dvec3 mix = f * inner + (1 - f) * outer;
            expectNear(p, mix, 2e-3, "edge pixel " + std::to_string(x) + "," + std::to_string(y));
        }
    EXPECT_GT(edgePixels, 40);
}
