// The second hunt for hard cases (docs/accuracy.md, "Hard cases
// (2026-12-20, second session)"): scenes at the edges of the renderer's
// numbers, each in every intra-slab order against the slab reference (same
// slices, so only float, coverage and storage order may differ:
// reference_comparison.h) and against the exact reference (the slices'
// discretisation too, which must shrink as the slices grow).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/scene_file.h"
#include "render/error_metrics.h"
#include "render/reference/reference_renderer.h"
#include "render/slab_renderer.h"
#include "tests/render/gl_test_support.h"
#include "tests/render/reference_comparison.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

struct EdgeCase {
    const char* name;
    std::vector<int> layers;  // per mesh, the most layers one ray meets (opaque meshes: ignored)
    double edgeShare = 0.05;  // the most of the image left out as edges (below)
    // The exact reference in a test's time: a transfer-function segment 1e-6
    // of the scalar wide makes it halve every step 12 times wherever the data
    // changes (its scalar rule is global), over 120 s for this 64 x 64 image.
    bool exactInTime = true;
};

void PrintTo(const EdgeCase& c, std::ostream* out) { *out << c.name; }

// tests/scenes/<name>.json; the slab correction on in each.
const EdgeCase kEdgeCases[] = {
    {"coplanar_with_box_faces", {1, 1, 1}},  // quads on the gel's front, back and side faces, seen obliquely
    {"nearly_edge_on_quad", {1, 1}},         // a quad 0.05 degrees from edge-on, in front of another
    {"grazing_thin_slab", {1}},              // a 2 mm slab of gel seen 1 degree from its plane
    {"voxels_0_01_mm", {1}},                 // a 0.64 mm cube of 0.01 mm voxels
    {"voxels_50_mm", {1}},                   // a 400 mm cube of 50 mm voxels of noise
    {"transfer_function_step", {1}, 0.05, false},  // opacity 0 to 0.4 over 1e-6 of the scalar, over noise
    // Opacity 1 per mm in a sphere of binary data, an opaque quad in it: the
    // surface is a step within 1/128 pixel wherever a slice meets it there.
    {"opaque_transfer_function", {1, 0}, 0.15},
    {"one_voxel_thick", {1}},                // 64 x 64 x 1 voxels, head on
    {"one_voxel_thick_oblique", {1}},        // the same from 45 degrees
    {"one_voxel", {1}},                      // a single 10 mm voxel
    {"one_pixel_image", {1}},                // a 1 x 1 image
    {"far_camera_5_m", {1, 1}},              // 5 m away, 1 degree: quads 0.1 mm apart
    {"far_camera_40_m", {1, 1}},             // 40 m away, the box 8 pixels wide
    {"camera_inside_near_quad", {1, 1}},     // the eye in the gel, a quad just ahead and one behind the eye
    {"collinear_triangle_on_a_pixel_ray", {1, 1}},  // zero-area triangles, one on the rays of a pixel row
};

Scene loadEdgeCase(const std::string& name) {
    return loadSceneFile((std::filesystem::path(DOVETAIL_SOURCE) / "tests/scenes" / (name + ".json")).string());
}

}  // namespace

class EdgeCases : public ::testing::TestWithParam<EdgeCase> {};

// Every order against the slab reference: bsp and per-pixel within float,
// storage order and adaptive within the storage-order bound. Left out: the
// pixels with a step in the reference larger than the bound within 1/128
// pixel of their samples (stepsWithin: an edge that llvmpipe's 1/256-pixel
// snapping may put on either side of the sample), at most `edgeShare` of the
// image, so that most of it is checked.
TEST_P(EdgeCases, EveryOrderStaysWithinItsBoundOfTheSlabReference) {
    Scene scene = loadEdgeCase(GetParam().name);
    ASSERT_TRUE(scene.render.attenuationCorrection);
    const double storageBound = storageOrderBound(scene, GetParam().layers);
    render(scene);  // makes the context current for the sample positions
    const Image reference = renderReference(scene, slabReferenceOptions(scene));
    const std::vector<bool> exactEdges = stepsWithin(scene, reference, floatBound(scene)),
                            storageEdges = stepsWithin(scene, reference, storageBound + floatBound(scene));
    for (IntraSlabOrder order :
         {IntraSlabOrder::Bsp, IntraSlabOrder::PerPixel, IntraSlabOrder::None, IntraSlabOrder::Adaptive}) {
        scene.render.intraSlabOrder = order;
        const bool exact = order == IntraSlabOrder::Bsp || order == IntraSlabOrder::PerPixel;
        const std::string label = std::string(GetParam().name) + " " + intraSlabOrderName(order);
        size_t excluded = 0;
        const double bound = (exact ? 0.0 : storageBound) + floatBound(scene);
        const double worst = worstErrorOutside(render(scene), reference, exact ? exactEdges : storageEdges, excluded);
        std::printf("%s: at most %.2e against the slab reference (bound %.2e), %zu pixels left out\n", label.c_str(),
                    worst, bound, excluded);
        EXPECT_LE(worst, bound) << label;
        EXPECT_LE(excluded, size_t(GetParam().edgeShare * scene.render.width * scene.render.height))
            << label << ": too many edge pixels";
        ::testing::Test::RecordProperty(label + "_max_error_vs_slab", std::to_string(worst));
    }
}

INSTANTIATE_TEST_SUITE_P(SecondHunt, EdgeCases, ::testing::ValuesIn(kEdgeCases),
                         [](const ::testing::TestParamInfo<EdgeCase>& info) { return std::string(info.param.name); });

// Against the exact reference, in the bsp order: the slices' discretisation
// (the slab model's error) shrinks or stays as the slices go from 64 to 256
// in every case; a breakdown of the numbers at thin slabs (depth precision,
// a far eye, tiny voxels) would make it grow instead. Allowed growth: the
// float bound at 256 slices, four times over (RMSE and max of a few pixels
// at the volume's silhouette, where the slices' edges crowd within llvmpipe's
// 1/256-pixel snapping as they grow in number: far_camera_5_m).
TEST_P(EdgeCases, ErrorAgainstTheExactReferenceDoesNotGrowWithTheSlices) {
    if (!GetParam().exactInTime) GTEST_SKIP() << "the exact reference takes minutes here (kEdgeCases)";
    Scene scene = loadEdgeCase(GetParam().name);
    scene.render.intraSlabOrder = IntraSlabOrder::Bsp;
    const Image exact = renderReference(scene, ReferenceOptions{});
    double rmse[2];
    int k = 0;
    for (int slices : {64, 256}) {
        scene.render.slices = slices;
        ErrorMetrics error = compareImages(render(scene), exact);
        rmse[k++] = error.rmse;
        std::printf("%s, %d slices: against the exact reference %s\n", GetParam().name, slices, error.line().c_str());
        ::testing::Test::RecordProperty(std::string(GetParam().name) + "_rmse_vs_exact_" + std::to_string(slices),
                                        std::to_string(error.rmse));
    }
    EXPECT_LE(rmse[1], rmse[0] + 4 * floatBound(scene)) << GetParam().name;
}
