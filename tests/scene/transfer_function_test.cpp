#include <cmath>

#include <gtest/gtest.h>

#include "scene/transfer_function.h"

using namespace dovetail;

TEST(TransferFunction, PiecewiseLinearAndClampedBeyondThePoints) {
    TransferFunction f;
    f.points = {{0.0, {0, 0, 0, 0}}, {10.0, {1, 0.5, 0, 0.8}}};
    EXPECT_DOUBLE_EQ(f.evaluate(5.0).r, 0.5);
    EXPECT_DOUBLE_EQ(f.evaluate(5.0).a, 0.4);
    EXPECT_DOUBLE_EQ(f.evaluate(-3.0).a, 0.0);
    EXPECT_DOUBLE_EQ(f.evaluate(30.0).g, 0.5);
}

TEST(TransferTable, HoldsExtinctionPerMillimetre) {
    TransferFunction f;
    f.unitDistance = 2.0;
    f.points = {{0.0, {1, 1, 1, 0.5}}, {1.0, {1, 1, 1, 0.5}}};
    TransferTable table = buildTransferTable(f);
    // A layer of unit_distance mm has opacity 0.5: sigma = ln 2 / 2.
    EXPECT_NEAR(table.lookup(0.3).a, std::log(2.0) / 2.0, 1e-7);
}

TEST(TransferTable, MatchesTheFunctionAtItsEntries) {
    TransferFunction f;
    f.points = {{-1000.0, {0, 0, 0, 0}}, {0.0, {1, 0, 0, 0.1}}, {3000.0, {1, 1, 1, 0.9}}};
    TransferTable table = buildTransferTable(f);
    for (int i = 0; i < TransferTable::kSize; i += 97) {
        double s = table.scalarMin + (table.scalarMax - table.scalarMin) * i / (TransferTable::kSize - 1);
        glm::dvec4 expected = f.evaluate(s);
        glm::dvec4 got = table.lookup(s);
        EXPECT_NEAR(got.r, expected.r, 1e-6);
        EXPECT_NEAR(got.a, -std::log(1.0 - expected.a), 1e-5);
    }
}

TEST(TransferTable, OpacityOneStaysFinite) {
    TransferFunction f;
    f.points = {{0.0, {1, 1, 1, 1}}};
    TransferTable table = buildTransferTable(f);
    double sigma = table.lookup(0.0).a;
    EXPECT_TRUE(std::isfinite(sigma));
    EXPECT_NEAR(1.0 - std::exp(-sigma), 1.0, 1e-6);
}
