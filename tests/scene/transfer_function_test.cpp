#include <cmath>

#include <gtest/gtest.h>

#include "scene/transfer_function.h"

using namespace dovetail;

TEST(TransferFunction, PiecewiseLinearAndClampedBeyondThePoints) {
    TransferFunction f;
    f.points = {{0.0, {0, 0, 0, 0}}, {10.0, {1, 0.5, 0, 0.8}}, {20.0, {0, 0, 1, 0.2}}};
    EXPECT_DOUBLE_EQ(f.evaluate(5.0).r, 0.5);
    EXPECT_DOUBLE_EQ(f.evaluate(5.0).a, 0.4);
    EXPECT_DOUBLE_EQ(f.evaluate(15.0).b, 0.5);
    EXPECT_DOUBLE_EQ(f.evaluate(10.0).g, 0.5);
    EXPECT_DOUBLE_EQ(f.evaluate(-3.0).a, 0.0);
    EXPECT_DOUBLE_EQ(f.evaluate(30.0).a, 0.2);
}

TEST(TransferFunction, ExtinctionPerMillimetre) {
    TransferFunction f;
    f.unitDistance = 2.0;
    f.points = {{0.0, {1, 1, 1, 0.5}}};
    // A layer of unit_distance mm has opacity 0.5: sigma = ln 2 / 2.
    EXPECT_NEAR(f.extinction(0.3), std::log(2.0) / 2.0, 1e-15);
    // So 2 mm pass exp(-2 sigma) = 1/2 of the light.
    EXPECT_NEAR(std::exp(-2.0 * f.extinction(0.3)), 0.5, 1e-15);
}

TEST(TransferFunction, OpacityOneStaysFinite) {
    TransferFunction f;
    f.points = {{0.0, {1, 1, 1, 1}}};
    double sigma = f.extinction(0.0);
    EXPECT_TRUE(std::isfinite(sigma));
    EXPECT_NEAR(std::exp(-sigma), 1e-7, 1e-12);
}
