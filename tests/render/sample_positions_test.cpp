// The reference's samples must lie where the GL context's rasteriser puts
// them: an opaque white triangle with edges at many sub-pixel offsets, on
// black, covers k of a pixel's N samples, so the resolved GL pixel is k / N and
// the reference, tracing the context's sample positions, must count the same k.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "render/reference/reference_renderer.h"
#include "render/sample_positions.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

// One opaque unlit triangle whose three edges cross the 48x48 view at slopes
// that sweep the sub-pixel offsets, in front of nothing.
Scene wedgeScene(int msaa) {
    Scene scene = headOnScene(48, 1, true);
    scene.render.msaa = msaa;
    Mesh wedge;
    wedge.positions = {{3.1, 5.3, 100.0}, {61.7, 17.9, 100.0}, {21.3, 60.2, 100.0}};
    wedge.color = glm::vec4(1.0f);
    wedge.lit = false;
    scene.meshes.push_back(wedge);
    return scene;
}

struct Mismatches {
    size_t defined = 0;    // pixels whose coverage is decided farther than 1/128 pixel from every sample
    size_t ambiguous = 0;  // the others, left out (llvmpipe snaps to 1/256 pixel)
};

// Pixels where GL and the reference count different samples inside.
Mismatches countMismatches(const Scene& scene, const Image& gl, ReferenceOptions options) {
    Image reference = renderReference(scene, options);
    std::vector<bool> ambiguous(reference.pixels.size(), false);
    const double d = 1.0 / 128;
    for (glm::dvec2 shift : {glm::dvec2(d, d), glm::dvec2(-d, d), glm::dvec2(d, -d), glm::dvec2(-d, -d)}) {
        ReferenceOptions moved = options;
        moved.sampleOffset = shift;
        Image image = renderReference(scene, moved);
        for (size_t i = 0; i < image.pixels.size(); ++i)
            if (image.pixels[i].r != reference.pixels[i].r) ambiguous[i] = true;
    }
    Mismatches result;
    // Coverage values are multiples of 1/N (N at most 16): half a step apart
    // is a different count; float rounding of the resolve is far below that.
    for (size_t i = 0; i < gl.pixels.size(); ++i) {
        if (std::abs(gl.pixels[i].r - reference.pixels[i].r) <= 1.0 / 32) continue;
        ++(ambiguous[i] ? result.ambiguous : result.defined);
    }
    return result;
}

}  // namespace

// For every sample count the context gives (llvmpipe: 2 asked gives 4, 8 and
// 16 are refused), the reference with the context's positions counts what GL
// covers on every defined pixel; the same positions mirrored top to bottom (the
// y-up convention taken as y-down) do not, so the test can tell the two.
TEST(SamplePositions, ReferenceCoversWhatTheContextCovers) {
    int tried = 0;
    for (int msaa : {2, 4, 8, 16}) {
        Scene scene = wedgeScene(msaa);
        Image gl;
        try {
            gl = render(scene);  // makes the shared context current
        } catch (const std::runtime_error&) {
            continue;  // the context has no target with this many samples
        }
        ++tried;
        SamplePattern pattern = querySamplePattern(msaa);
        EXPECT_GE(pattern.count, msaa);
        ASSERT_EQ(pattern.positions.size(), size_t(pattern.count));
        ReferenceOptions options;
        options.samplePositions = pattern.positions;
        Mismatches mismatches = countMismatches(scene, gl, options);
        EXPECT_EQ(mismatches.defined, 0u) << msaa << " samples asked";
        EXPECT_LE(mismatches.ambiguous, 48u) << msaa << " samples asked: along the edges, a pixel a row at most";

        std::vector<glm::dvec2> mirrored;
        for (const glm::dvec2& p : pattern.positions) mirrored.push_back({p.x, 1.0 - p.y});
        std::vector<glm::dvec2> sortedMirror = mirrored, sortedPattern = pattern.positions;
        auto less = [](const glm::dvec2& a, const glm::dvec2& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; };
        std::sort(sortedMirror.begin(), sortedMirror.end(), less);
        std::sort(sortedPattern.begin(), sortedPattern.end(), less);
        if (sortedMirror == sortedPattern) continue;  // a symmetric pattern: nothing to tell apart
        options.samplePositions = mirrored;
        EXPECT_GT(countMismatches(scene, gl, options).defined, 10u) << msaa << " samples asked, mirrored";
    }
    EXPECT_GE(tried, 1);
}

TEST(SamplePositions, OneSampleIsThePixelCentre) {
    render(wedgeScene(1));  // makes the shared context current
    SamplePattern pattern = querySamplePattern(1);
    EXPECT_EQ(pattern.count, 1);
    ASSERT_EQ(pattern.positions.size(), 1u);
    EXPECT_EQ(pattern.positions[0], glm::dvec2(0.5, 0.5));
}

// GL's positions grow upwards from the pixel's bottom edge; the reference's
// downwards from its top edge (an Image's row 0 is the top).
TEST(SamplePositions, GlConventionIsFlippedInY) {
    EXPECT_EQ(fromGlSamplePosition({0.375, 0.125}), glm::dvec2(0.375, 0.875));
    EXPECT_EQ(fromGlSamplePosition({0.5, 0.5}), glm::dvec2(0.5, 0.5));
}

TEST(SamplePositions, ReferenceRefusesMsaaWithoutPositions) {
    Scene scene = wedgeScene(4);
    EXPECT_THROW(renderReference(scene, ReferenceOptions{}), std::invalid_argument);
}
