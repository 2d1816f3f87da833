// The colour ranges behind the adaptive order's bound (order_bound.h),
// against the correction's formulas sampled densely (polygon.frag).
#include <cmath>

#include <gtest/gtest.h>

#include "render/order_bound.h"
#include "scene/procedural.h"

using namespace dovetail;

namespace {

Volume gel(const glm::dvec3& low, const glm::dvec3& high, double alpha) {
    Volume volume;
    ProceduralVolume description;
    description.dims = glm::ivec3(4);
    generateVolume(description, volume);
    volume.transfer.points = {{0.0, glm::dvec4(low, 0.0)}, {0.5, glm::dvec4(high, alpha)}, {1.0, glm::dvec4(low, 0.0)}};
    return volume;
}

}  // namespace

TEST(OrderBound, MediumBoundsTakeTheWorstOfEveryVolume) {
    // Scalars 0 to 1 reach the peak at 0.5; scalars 0.6 to 1 stay below it.
    std::vector<Volume> volumes = {gel({0.2, 0.4, 0.1}, {0.9, 0.5, 0.3}, 0.08), gel({0.1, 0.6, 0.2}, {0.3, 0.8, 0.9}, 0.5)};
    MediumBounds bounds = mediumBounds(volumes, {{0.0, 1.0}, {0.6, 1.0}});
    // The second volume's largest opacity on [0.6, 1] is at 0.6: 0.5 * 0.8.
    EXPECT_NEAR(bounds.extinction, -std::log(1.0 - 0.08) - std::log(1.0 - 0.4), 1e-12);
    EXPECT_EQ(bounds.color.low, glm::dvec3(0.1, 0.4, 0.1));
    EXPECT_NEAR(bounds.color.high.x, 0.9, 1e-12);
    EXPECT_NEAR(bounds.color.high.y, 0.8 * 0.8 + 0.6 * 0.2, 1e-12);  // at 0.6: 0.8 of the peak, 0.2 of the end
    EXPECT_NEAR(bounds.color.high.z, 0.9 * 0.8 + 0.2 * 0.2, 1e-12);
}

// Every colour the shader can composite lies in the range, and the range's
// ends are reached (so the bound is no wider than it must be).
TEST(OrderBound, CorrectedRangeHoldsEveryCorrectedColour) {
    MediumBounds medium;
    medium.extinction = 0.1;
    medium.color = {glm::dvec3(0.9, 0.1, 0.5), glm::dvec3(1.0, 0.3, 0.5)};
    Mesh mesh;
    mesh.color = glm::vec4(0.3f, 0.6f, 0.9f, 0.4f);
    for (bool lit : {false, true}) {
        mesh.lit = lit;
        ColorRange shaded = shadedRange(mesh);
        const double opacity = 0.28;
        ColorRange range = correctedRange(shaded, medium, opacity);
        glm::dvec3 least(1e9), most(-1e9);
        const int steps = 20;
        for (int i = 0; i <= steps; ++i)
            for (int j = 0; j <= steps; ++j)
                for (int k = 0; k <= steps; ++k) {
                    glm::dvec3 c = glm::mix(shaded.low, shaded.high, double(i) / steps);
                    glm::dvec3 e = glm::mix(medium.color.low, medium.color.high, double(j) / steps);
                    double a = opacity * k / steps;
                    for (glm::dvec3 corrected : {(c - a * e) / (1.0 - a), (1.0 - a) * c + a * e}) {
                        least = glm::min(least, corrected);
                        most = glm::max(most, corrected);
                    }
                }
        for (int c = 0; c < 3; ++c) {
            // Sampled on a grid that contains the corners: equal up to rounding.
            EXPECT_NEAR(range.low[c], least[c], 1e-12) << "lit " << lit << " channel " << c;
            EXPECT_NEAR(range.high[c], most[c], 1e-12) << "lit " << lit << " channel " << c;
        }
    }
    EXPECT_EQ(correctedRange(shadedRange(mesh), medium, 0.0).low, shadedRange(mesh).low);
}

TEST(OrderBound, PairBoundIsThePapersTermOverTheRanges) {
    ColorRange a{glm::dvec3(0.2, 0.5, 0.5), glm::dvec3(0.4, 0.5, 0.5)}, b{glm::dvec3(0.3, 0.1, 0.5), glm::dvec3(0.3, 0.2, 0.5)};
    // Worst channel: y, 0.5 - 0.1.
    EXPECT_NEAR(pairBound(0.5, a, 0.6, b), 0.5 * 0.6 * 0.4, 1e-15);
    // One colour, one range of width w: w.
    EXPECT_NEAR(pairBound(0.5, a, 0.5, a), 0.25 * 0.2, 1e-15);
    ColorRange point{glm::dvec3(0.3), glm::dvec3(0.3)};
    EXPECT_EQ(pairBound(0.5, point, 0.7, point), 0.0);
}
