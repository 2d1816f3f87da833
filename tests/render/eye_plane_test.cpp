// Triangles that cross the eye plane (part of them behind the camera): a
// translucent floor passing under the eye and on through the gel. Every slab
// assignment must give the bucketing's image ("the same image", design.md),
// and that image the slab reference's.
//
// Tolerances: one translucent mesh of one colour, so no order error; float
// rounding of 32 slices and two layers (1e-4, as in the hard cases); pixels
// whose reference value changes when the sample moves by 1/128 pixel are left
// out (the rasteriser snaps to 1/256 pixel), as in hard_case_test.cpp.
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "bench/paper_assignments.h"
#include "render/error_metrics.h"
#include "render/reference/reference_renderer.h"
#include "scene/procedural.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

// The box of gel seen from z = 200, and a floor 12 mm below the eye from
// 60 mm behind it to beyond the box.
Scene floorThroughTheEyePlane() {
    Scene scene = headOnScene(64, 32, false);
    scene.volumes.push_back(gelBox({0.3, 0.5, 0.9}, 0.02));
    Mesh floor;
    ProceduralMesh description;
    description.size = glm::dvec3(104.0, 280.0, 0.0);
    generateMesh(description, floor);
    // The quad's y axis runs along world -z, from z = 260 to z = -20.
    floor.transform = glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(32.0, 20.0, 120.0)), glm::radians(-90.0),
                                  glm::dvec3(1.0, 0.0, 0.0));
    floor.color = glm::vec4(0.9f, 0.4f, 0.1f, 0.5f);
    floor.lit = false;
    scene.meshes.push_back(floor);
    return scene;
}

// Pixels whose reference value depends on where, within 1/128 pixel, the sample lies.
std::vector<bool> coverageAmbiguous(const Scene& scene, const Image& reference) {
    std::vector<bool> ambiguous(reference.pixels.size(), false);
    const double d = 1.0 / 128;
    for (glm::dvec2 shift : {glm::dvec2(d, d), glm::dvec2(-d, d), glm::dvec2(d, -d), glm::dvec2(-d, -d)}) {
        ReferenceOptions options;
        options.mode = ReferenceMode::Slab;
        options.sampleOffset = shift;
        Image moved = renderReference(scene, options);
        for (size_t i = 0; i < moved.pixels.size(); ++i)
            if (glm::length(glm::dvec3(moved.pixels[i] - reference.pixels[i])) > 1e-3) ambiguous[i] = true;
    }
    return ambiguous;
}

}  // namespace

TEST(EyePlane, TrianglesCrossingItReachEverySlabAssignment) {
    Scene scene = floorThroughTheEyePlane();
    Image buckets = render(scene);
    // The floor shows: below its far edge (row 41) the image differs from the gel alone.
    Scene gelOnly = scene;
    gelOnly.meshes.clear();
    Image gel = render(gelOnly);
    int floorPixels = 0;
    for (int y = 44; y < 64; ++y)
        for (int x = 0; x < 64; ++x) floorPixels += glm::length(glm::dvec3(buckets.at(x, y) - gel.at(x, y))) > 0.05;
    EXPECT_EQ(floorPixels, 20 * 64);

    // The slab reference (the correction off, as it models).
    ReferenceOptions options;
    options.mode = ReferenceMode::Slab;
    Image reference = renderReference(scene, options);
    std::vector<bool> ambiguous = coverageAmbiguous(scene, reference);
    size_t defined = 0;
    double worst = 0.0;
    for (size_t i = 0; i < buckets.pixels.size(); ++i) {
        if (ambiguous[i]) continue;
        ++defined;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(buckets.pixels[i][c] - reference.pixels[i][c])));
    }
    EXPECT_GT(defined, buckets.pixels.size() * 9 / 10);
    EXPECT_LE(worst, 1e-4 + scene.render.slices * std::ldexp(1.0, -22));

    paper_assignments::provide();  // benchmark code, off the production path
    for (SlabAssignment assignment : {SlabAssignment::Naive, SlabAssignment::ActiveList, SlabAssignment::CpuClip}) {
        scene.render.slabAssignment = assignment;
        ErrorMetrics difference = compareImages(buckets, render(scene));
        EXPECT_LE(difference.maxAbs, 1.0 / 255) << slabAssignmentName(assignment) << ": worst at " << difference.worstX
                                                << ", " << difference.worstY;
    }
}
