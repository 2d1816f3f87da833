// The fits quality by budget chooses slices with, on synthetic data whose
// parameters are known.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "render/quality_model.h"

namespace dovetail {
namespace {

TEST(QualityModel, PowerLawFitRecoversItsParameters) {
    std::vector<ErrorSample> samples;
    for (int slices : {16, 32, 64, 128}) samples.push_back({slices, 0.9 / std::pow(slices, 1.3)});
    PowerLaw fit = fitPowerLaw(samples);
    // Exact data: only rounding of log and exp (1e-12 relative) separates them.
    EXPECT_NEAR(fit.c, 0.9, 1e-9);
    EXPECT_NEAR(fit.p, 1.3, 1e-12);
}

TEST(QualityModel, PowerLawFitAveragesOutNoiseInLogSpace) {
    // A factor 1.1 up, down, down, up: its logs (+, -, -, +) are orthogonal
    // to the centred log slice counts (-1.5, -0.5, 0.5, 1.5 doublings) and sum
    // to zero, so the least-squares line is the noise-free one.
    std::vector<ErrorSample> samples{{16, 0.5 / 16 * 1.1}, {32, 0.5 / 32 / 1.1}, {64, 0.5 / 64 / 1.1},
                                     {128, 0.5 / 128 * 1.1}};
    PowerLaw fit = fitPowerLaw(samples);
    EXPECT_NEAR(fit.p, 1.0, 1e-12);
    EXPECT_NEAR(fit.c, 0.5, 1e-12);
}

TEST(QualityModel, ZeroErrorsAreLeftOutAndTooFewSamplesRefused) {
    PowerLaw fit = fitPowerLaw({{8, 0.0}, {16, 0.25}, {64, 0.0625}});
    EXPECT_NEAR(fit.p, 1.0, 1e-12);
    EXPECT_NEAR(fit.c, 4.0, 1e-12);
    EXPECT_THROW(fitPowerLaw({{8, 0.0}, {16, 0.25}}), std::invalid_argument);
    EXPECT_THROW(fitPowerLaw({{16, 0.25}, {16, 0.2}}), std::invalid_argument);
}

TEST(QualityModel, FewestSlicesUnderTheError) {
    PowerLaw law{1.0, 1.0};  // error 1 / n
    EXPECT_EQ(law.slicesFor(0.01, 1000), 100);   // exactly 1/100 meets it
    EXPECT_EQ(law.slicesFor(0.0099, 1000), 102);  // 1/101 = 0.00990099 > 0.0099
    EXPECT_LE(law.at(law.slicesFor(0.0123, 1000)), 0.0123);
    EXPECT_GT(law.at(law.slicesFor(0.0123, 1000) - 1), 0.0123);
    EXPECT_EQ(law.slicesFor(1e-9, 500), 500);  // capped
    EXPECT_EQ(law.slicesFor(2.0, 500), 1);
}

TEST(QualityModel, TimeFitRecoversFixedAndPerSlicePixelCost) {
    const double a = 4.0, b = 2e-6, pixels = 300.0 * 300.0;
    std::vector<TimedFrame> frames;
    for (double slices : {16.0, 64.0, 256.0}) frames.push_back({slices, pixels, a + b * slices * pixels});
    TimeModel model = fitTimeModel(frames);
    EXPECT_NEAR(model.a, a, 1e-9);
    EXPECT_NEAR(model.b, b, 1e-15);
    // (40 - 4) / (2e-6 x 90000) = 200 slices.
    EXPECT_EQ(model.slicesFor(40.0, pixels, 1000), 200);
    EXPECT_EQ(model.slicesFor(3.0, pixels, 1000), 0);  // under the fixed part
}

TEST(QualityModel, OneWorkAmountGoesThroughTheOrigin) {
    TimeModel model = fitTimeModel({{100.0, 1000.0, 50.0}, {100.0, 1000.0, 70.0}});
    EXPECT_EQ(model.a, 0.0);
    EXPECT_NEAR(model.b, 60.0 / 1e5, 1e-15);
    // A negative fixed part (noise) is no model of a frame: through the origin too.
    TimeModel noisy = fitTimeModel({{10.0, 1.0, 1.0}, {20.0, 1.0, 5.0}});
    EXPECT_EQ(noisy.a, 0.0);
    EXPECT_NEAR(noisy.b, 6.0 / 30.0, 1e-15);
    EXPECT_THROW(fitTimeModel({{0.0, 100.0, 5.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace dovetail
