// The adaptive order's bound with the slab attenuation correction on. The
// correction rewrites each fragment's colour by the medium between it and the
// slice drawn on its wrong side, so two layers of one colour no longer
// composite alike in either order: their corrected colours depend on their
// depths. The paper's bound a_i a_j |C_i - C_j| must take the colours that
// are composited (docs/design.md, "The adaptive order"); taking the meshes'
// colours, it said 0 and nothing was sorted.
//
// Scene: two balls of one colour crossing each other in a coloured gel, cut
// into 8 mm slabs (the medium's share on a fragment's wrong side reaches 4 mm:
// opacity up to 0.28), correction on.
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "render/error_metrics.h"
#include "scene/procedural.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

Mesh ball(const glm::dvec3& centre) {
    Mesh mesh;
    ProceduralMesh description;
    description.shape = MeshShape::Sphere;
    description.radius = 14.0;
    description.segments = 40;
    description.rings = 20;
    generateMesh(description, mesh);
    mesh.transform = glm::translate(glm::dmat4(1.0), centre);
    mesh.color = glm::vec4(0.3f, 0.6f, 0.9f, 0.4f);
    mesh.lit = false;
    return mesh;
}

Scene sameColouredBallsInGel(bool correction) {
    Scene scene = headOnScene(64, 8, false);
    scene.volumes.push_back(gelBox({0.9, 0.5, 0.1}, 0.08));
    scene.meshes = {ball({26.0, 32.0, 34.0}), ball({38.0, 30.0, 30.0})};
    scene.render.attenuationCorrection = correction;
    return scene;
}

Image renderWith(Scene scene, IntraSlabOrder order) {
    scene.render.intraSlabOrder = order;
    return render(scene);
}

}  // namespace

TEST(AdaptiveBound, SortsSameColouredLayersTheCorrectionSetsApart) {
    Scene scene = sameColouredBallsInGel(true);
    Image bsp = renderWith(scene, IntraSlabOrder::Bsp);
    // Storage order errs here (so the bound has something to find) ...
    ErrorMetrics none = compareImages(renderWith(scene, IntraSlabOrder::None), bsp);
    EXPECT_GT(none.maxAbs, 2.0 / 255);
    EXPECT_GT(none.shareOver1, 0.0);
    // ... and adaptive sorts those slabs: the bsp image, within the 1/255 of
    // unsplit against split triangles (as in the hard cases).
    ErrorMetrics adaptive = compareImages(renderWith(scene, IntraSlabOrder::Adaptive), bsp);
    EXPECT_LE(adaptive.maxAbs, 1.0 / 255) << "worst at " << adaptive.worstX << ", " << adaptive.worstY;
    scene.render.intraSlabOrder = IntraSlabOrder::Adaptive;
    FrameStats stats = renderStats(scene);
    EXPECT_GT(stats.slabsSorted, 0);
    EXPECT_LE(stats.largestUnsortedBound, scene.render.adaptiveTolerance);
}

// Without the correction the same scene composites alike in any order: the
// bound stays 0, nothing is sorted, the image is storage order's bit for bit.
TEST(AdaptiveBound, SameColouredLayersWithoutTheCorrectionNeedNoSorting) {
    Scene scene = sameColouredBallsInGel(false);
    EXPECT_EQ(compareImages(renderWith(scene, IntraSlabOrder::None), renderWith(scene, IntraSlabOrder::Adaptive)).maxAbs,
              0.0);
    scene.render.intraSlabOrder = IntraSlabOrder::Adaptive;
    FrameStats stats = renderStats(scene);
    EXPECT_EQ(stats.slabsSorted, 0);
    EXPECT_EQ(stats.largestUnsortedBound, 0.0);
}
