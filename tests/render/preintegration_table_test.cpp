// The pre-integration table against closed forms: a piecewise-linear transfer
// function's opacity a(s) and colour are linear in s on each segment, so the
// means over a ramp of sigma = -ln(1 - a) and of sigma times a colour channel
// have antiderivatives in a:
//   int -ln(1 - a) da = (1 - a) ln(1 - a) + a                       (H)
//   int -a ln(1 - a) da = K(1 - a),  K(b) = b ln b - b - b^2/2 ln b + b^2/4
#include <cmath>

#include <gtest/gtest.h>

#include "render/preintegration_table.h"

using namespace dovetail;

namespace {

double H(double a) { return (1 - a) * std::log1p(-a) + a; }
double K(double b) { return b * std::log(b) - b - 0.5 * b * b * std::log(b) + 0.25 * b * b; }

// Red fading to blue while the opacity of 1 mm rises from 0 to 0.5 over
// [0, 40], then constant: a = s / 80, blue = s / 40 = 2a, red = 1 - 2a.
TransferFunction redToBlue() {
    TransferFunction function;
    function.points = {{0.0, glm::dvec4(1, 0, 0, 0)}, {40.0, glm::dvec4(0, 0, 1, 0.5)}};
    return function;
}

// The closed-form means over the ramp [s0, s1], 0 <= s0 < s1.
glm::dvec4 closedFormMeans(double s0, double s1) {
    double sigma = 0.0, blue = 0.0;
    double r0 = std::min(s0, 40.0), r1 = std::min(s1, 40.0);  // the ramp's part on the segment
    if (r1 > r0) {
        sigma += 80.0 * (H(r1 / 80) - H(r0 / 80));
        blue += 160.0 * (K(1 - r1 / 80) - K(1 - r0 / 80));  // int sigma 2a ds = 80 int 2a(-ln(1-a)) da
    }
    double flat = s1 - std::max(s0, 40.0);  // beyond the last point: sigma = ln 2, blue
    if (flat > 0) {
        sigma += flat * std::log(2.0);
        blue += flat * std::log(2.0);
    }
    double length = s1 - s0;
    return glm::dvec4((sigma - blue) / length, 0.0, blue / length, sigma / length);
}

}  // namespace

TEST(PreintegrationTable, RampMeansMatchTheClosedForm) {
    TransferFunction function = redToBlue();
    for (auto [s0, s1] : {std::pair{0.0, 40.0}, {0.0, 63.0}, {10.0, 30.0}, {35.0, 50.0}, {45.0, 60.0}, {0.0, 1e-3}}) {
        glm::dvec4 expected = closedFormMeans(s0, s1), mean = rampMeans(function, s0, s1);
        // Simpson's rule on 32 intervals (h <= 40 / 32): the mean is off by at
        // most h^4 max|f''''| / 180. For sigma = -ln(1 - s / 80) on a <= 0.5,
        // f'''' <= 6 2^4 / 80^4 = 2.3e-6; for sigma blue (times s / 40) it
        // adds 4 f''' / 40 <= 3.1e-6: 5.5e-6, so 7.4e-8 on the mean.
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(mean[c], expected[c], 7.4e-8) << s0 << " " << s1 << " channel " << c;
        // The ramp's direction does not matter to its means.
        EXPECT_EQ(rampMeans(function, s1, s0), mean);
    }
    // An empty ramp is the value at its scalar.
    EXPECT_NEAR(rampMeans(function, 20.0, 20.0).a, -std::log1p(-0.25), 1e-15);
}

TEST(PreintegrationTable, NodesHoldTheClosedFormInFloat) {
    TransferFunction function = redToBlue();
    PreintegrationTable table(function, 0.0, 63.0, 64);  // one node per unit of scalar
    for (auto [i, j] : {std::pair{0, 63}, {63, 0}, {10, 30}, {35, 50}, {45, 60}, {0, 1}}) {
        glm::dvec4 expected = closedFormMeans(std::min(i, j), std::max(i, j));
        glm::dvec4 entry = table.lookup(i, j);
        // Stored as float: half an ulp, 2^-24 relative.
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(entry[c], expected[c], 1e-7 * std::abs(expected[c]) + 1e-12) << i << " " << j;
    }
    // The diagonal: the transfer function itself.
    EXPECT_NEAR(table.lookup(20.0, 20.0).a, -std::log1p(-0.25), 1e-7);
}

// Between nodes the lookup interpolates bilinearly (as GL's filter): at the
// middle of four nodes, their mean.
TEST(PreintegrationTable, LookupInterpolatesBetweenNodes) {
    PreintegrationTable table(redToBlue(), 0.0, 63.0, 64);
    glm::dvec4 corners = 0.25 * (table.lookup(10, 30) + table.lookup(11, 30) + table.lookup(10, 31) + table.lookup(11, 31));
    glm::dvec4 middle = table.lookup(10.5, 30.5);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(middle[c], corners[c], 1e-12);
    // Clamped beyond the value range, as the texture is at its edge.
    EXPECT_EQ(table.lookup(-5.0, 70.0), table.lookup(0.0, 63.0));
}
