// The per-pixel order's lists when they overflow, and the order of layers at
// exactly equal depth in every order.
//
// Overflow: a slab's fragments beyond the node pool, or a pixel's beyond the
// resolve's layers, were dropped (a quarter of a screen could lose every
// layer). The renderer now grows what overflowed and draws the frame again,
// or, past what the GPU can hold, draws it in the bsp order; the image is
// complete either way and the statistics say what was done.
//
// Equal depths (the coordinator's convention, issue 9 item 19): the later
// mesh in scene order is in front, and within a mesh the later triangle, as
// storage order paints them.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "render/error_metrics.h"
#include "scene/procedural.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

// `count` screen-filling unlit quads 0.01 mm apart in one slab of a faint gel,
// each its own colour, seen orthographically.
Scene stackOfQuads(int count, int pixels) {
    Scene scene = headOnScene(pixels, 4, true);  // 16 mm slabs
    scene.volumes.push_back(gelBox({0.5, 0.5, 0.5}, 0.01));
    for (int i = 0; i < count; ++i) {
        float t = float(i) / count;
        scene.meshes.push_back(flatSquare(34.0 + 0.01 * i, 500.0, {t, 1.0f - t, 0.5f + 0.4f * t, 0.1f}));
    }
    scene.render.intraSlabOrder = IntraSlabOrder::PerPixel;
    return scene;
}

Image renderInOrder(Scene scene, IntraSlabOrder order) {
    scene.render.intraSlabOrder = order;
    return render(scene);
}

}  // namespace

// Up to three layers a pixel (the third quad covers a part of the screen, so
// the nodes needed are no multiple of the pixels) against a budget of one
// node a pixel: the pool grows to hold the slab and the frame is drawn again;
// the image is the one a sufficient budget gives, bit for bit (the same
// fragments, sorted alike).
TEST(PerPixelOverflow, TooFewNodesGrowThePoolAndTheFrameIsComplete) {
    Scene scene = stackOfQuads(3, 32);
    scene.meshes[2] = flatSquare(34.02, 30.0, scene.meshes[2].color);
    scene.render.fragmentBudget = 4;
    Image enough = render(scene);
    scene.render.fragmentBudget = 1;
    EXPECT_EQ(compareImages(render(scene), enough).maxAbs, 0.0);
    FrameStats stats = renderStats(scene);
    EXPECT_GT(stats.fragmentOverflow, 0u);  // reported: it did not fit the budget asked
    EXPECT_EQ(stats.fragmentBudgetAsked, 1);
    EXPECT_GE(stats.fragmentBudgetUsed, 3);
    EXPECT_TRUE(stats.fragmentListsRedrawn);
    EXPECT_FALSE(stats.fragmentFallbackToBsp);
    EXPECT_FALSE(fragmentListReport(stats).empty());
    // Within a sufficient budget nothing is said.
    scene.render.fragmentBudget = 4;
    stats = renderStats(scene);
    EXPECT_EQ(stats.fragmentOverflow, 0u);
    EXPECT_FALSE(stats.fragmentListsRedrawn);
    EXPECT_TRUE(fragmentListReport(stats).empty());
}

// Forty layers in one pixel and slab, more than the resolve's 32: its layers
// grow. The image is the bsp order's (exact here: parallel quads), within
// the float rounding of 40 blends (40 * 2^-22).
TEST(PerPixelOverflow, TooManyLayersGrowTheResolve) {
    Scene scene = stackOfQuads(40, 16);
    scene.render.fragmentBudget = 64;
    ErrorMetrics difference = compareImages(render(scene), renderInOrder(scene, IntraSlabOrder::Bsp));
    EXPECT_LE(difference.maxAbs, 40 * std::ldexp(1.0, -22));
    FrameStats stats = renderStats(scene);
    EXPECT_GT(stats.fragmentOverflow, 0u);
    EXPECT_GE(stats.fragmentLayersUsed, 40);
    EXPECT_TRUE(stats.fragmentListsRedrawn);
}

// More layers in a pixel than the resolve can ever sort: the frame is drawn in
// the bsp order instead, and the statistics say so.
TEST(PerPixelOverflow, BeyondWhatTheListsCanHoldTheFrameFallsBackToBsp) {
    Scene scene = stackOfQuads(300, 8);
    scene.render.fragmentBudget = 64;
    for (Mesh& mesh : scene.meshes) mesh.color.a = 0.02f;
    EXPECT_EQ(compareImages(render(scene), renderInOrder(scene, IntraSlabOrder::Bsp)).maxAbs, 0.0);
    FrameStats stats = renderStats(scene);
    EXPECT_GT(stats.fragmentOverflow, 0u);
    EXPECT_TRUE(stats.fragmentFallbackToBsp);
    EXPECT_NE(fragmentListReport(stats).find("bsp"), std::string::npos);
}

// Two meshes with the very same quad, and one mesh holding a quad twice with
// different normals (lit, so the copies shade differently): in every order
// the later one is in front. Closed form over a transparent volume:
// c_front + (1 - a_front) c_back, premultiplied; 1e-4 for float rounding.
TEST(EqualDepths, TheLaterMeshAndTheLaterTriangleAreInFront) {
    const glm::vec4 first(0.9f, 0.2f, 0.1f, 0.5f), second(0.1f, 0.3f, 0.9f, 0.6f);
    Scene coincident = headOnScene(32, 16, true);
    coincident.volumes.push_back(gelBox({1.0, 1.0, 1.0}, 0.0));
    coincident.meshes = {flatSquare(32.3, 500.0, first), flatSquare(32.3, 500.0, second)};
    const glm::dvec3 expectedMeshes =
        glm::dvec3(second) * double(second.a) + (1.0 - second.a) * glm::dvec3(first) * double(first.a);

    Scene twice = headOnScene(32, 16, true);
    twice.volumes.push_back(gelBox({1.0, 1.0, 1.0}, 0.0));
    Mesh copies = flatSquare(32.3, 500.0, first);
    copies.lit = true;
    const size_t corners = copies.positions.size();
    copies.normals.assign(corners, glm::vec3(0.0f, 0.0f, 1.0f));  // facing the eye: shade 1
    for (size_t i = 0; i < corners; ++i) {
        copies.positions.push_back(copies.positions[i]);
        copies.normals.push_back(glm::vec3(0.0f, 0.6f, 0.8f));  // shade 0.3 + 0.7 * 0.8
    }
    twice.meshes = {copies};
    const double laterShade = 0.3 + 0.7 * 0.8;
    const glm::dvec3 color(first);
    const double a = first.a;
    const glm::dvec3 expectedTriangles = color * laterShade * a + (1.0 - a) * color * a;

    for (IntraSlabOrder order :
         {IntraSlabOrder::None, IntraSlabOrder::Bsp, IntraSlabOrder::Adaptive, IntraSlabOrder::PerPixel})
        for (auto [scene, expected, what] : {std::tuple{&coincident, expectedMeshes, "two meshes"},
                                             std::tuple{&twice, expectedTriangles, "one mesh"}}) {
            Image image = renderInOrder(*scene, order);
            int wrong = 0;
            for (const glm::vec4& p : image.pixels) wrong += glm::length(glm::dvec3(p) - expected) > 1e-4;
            EXPECT_EQ(wrong, 0) << what << ", " << intraSlabOrderName(order) << ": centre "
                                << image.at(16, 16).r << " " << image.at(16, 16).g << " " << image.at(16, 16).b;
        }
}
