// The half-open slab rule on real GL output: every sample of a translucent
// polygon is composited exactly once, whether it lies on a slice plane, crosses
// many slabs, or lies beside the volume. The volume is fully transparent, so a
// sample drawn once gives c*a + bg*(1 - a) and drawn twice visibly more.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

const glm::vec4 kColor(1.0f, 0.5f, 0.0f, 0.5f);
const glm::dvec3 kBackground(0.0, 0.25, 0.5);

Scene transparentBoxScene(int msaa, bool orthographic = true) {
    Scene scene = headOnScene(48, 64, orthographic);
    scene.camera.orthoHeight = 120.0;  // sees beside the box as well
    scene.camera.fovDegrees = 30.0;
    scene.render.msaa = msaa;
    scene.background = kBackground;
    scene.volumes.push_back(gelBox(glm::dvec3(1.0), 0.0));
    return scene;
}

// Each pixel must be the background mixed with one blend of the polygon in
// k / samples parts (k samples covered), and nothing else.
void expectEveryPixelBlendedOnce(const Image& image, int samples, int minimumCovered = 100) {
    glm::dvec3 once = glm::dvec3(kColor) * double(kColor.a) + kBackground * (1.0 - kColor.a);
    int covered = 0;
    for (const glm::vec4& p : image.pixels) {
        double best = 1e9;
        int bestK = 0;
        for (int k = 0; k <= samples; ++k) {
            glm::dvec3 level = kBackground + (once - kBackground) * (double(k) / samples);
            double error = glm::length(glm::dvec3(p) - level);
            if (error < best) best = error, bestK = k;
        }
        ASSERT_LT(best, 1e-5) << "pixel (" << p.r << ", " << p.g << ", " << p.b << ")";
        covered += bestK == samples;
    }
    EXPECT_GT(covered, minimumCovered);
}

}  // namespace

class SlabRule : public ::testing::TestWithParam<int> {};

TEST_P(SlabRule, PolygonCoplanarWithASliceIsDrawnOnce) {
    Scene scene = transparentBoxScene(GetParam());
    // 64 slices over depth [136, 200]: slice 10 at depth 189.5, world z = 10.5.
    scene.meshes.push_back(flatSquare(10.5, 30.0, kColor));
    expectEveryPixelBlendedOnce(render(scene), GetParam());
}

TEST_P(SlabRule, PolygonCrossingEverySlabIsDrawnOnce) {
  for (bool orthographic : {true, false}) {
    Scene scene = transparentBoxScene(GetParam(), orthographic);
    // A quad from z = 0.5 to z = 63.5 (vertices on slice planes 63 and 0),
    // reaching beyond the box in x, where the slabs continue as if infinite.
    Mesh quad;
    quad.positions = {{-20, 5, 0.5}, {84, 5, 0.5}, {84, 59, 63.5},
                      {-20, 5, 0.5}, {84, 59, 63.5}, {-20, 59, 63.5}};
    quad.color = kColor;
    quad.lit = false;
    scene.meshes.push_back(quad);
    expectEveryPixelBlendedOnce(render(scene), GetParam());
  }
}

TEST_P(SlabRule, PolygonsBehindInFrontAndBesideTheVolumeAreDrawnOnce) {
    Scene scene = transparentBoxScene(GetParam());
    Mesh behind = flatSquare(-30.0, 10.0, kColor), front = flatSquare(120.0, 10.0, kColor);
    behind.transform[3].x = 10;
    front.transform[3].x = 54;
    Mesh beside = flatSquare(20.0, 10.0, kColor);
    beside.transform[3].x = 90;  // outside the box in x, within its depth range
    scene.meshes = {behind, front, beside};
    // Three squares of 4 x 4 pixels: 48 pixels fully covered, fewer with MSAA edges.
    expectEveryPixelBlendedOnce(render(scene), GetParam(), 30);
}

INSTANTIATE_TEST_SUITE_P(Samples, SlabRule, ::testing::Values(1, 4),
                         [](const auto& info) { return "msaa" + std::to_string(info.param); });
