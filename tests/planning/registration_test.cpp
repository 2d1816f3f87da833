// Landmark registration against closed forms: exact points, a known rigid
// motion plus Gaussian noise (the TRE formula's prediction), refusals.
#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "planning/registration.h"

namespace dovetail {
namespace {

// Fiducials on an implant-sized body (tens of mm), not symmetric, so every
// principal axis has its own f_k.
std::vector<glm::dvec3> implantFiducials() {
    return {{0, 0, 0}, {40, 0, 5}, {10, 25, -3}, {-15, 10, 20}, {30, 30, 12}, {5, -20, 8}};
}

glm::dmat4 knownMotion() {
    glm::dmat4 motion = glm::translate(glm::dmat4(1.0), glm::dvec3(120.5, -43.0, 310.0));
    motion = glm::rotate(motion, 0.7, glm::normalize(glm::dvec3(0.3, -1.0, 0.5)));
    return motion;
}

std::vector<glm::dvec3> moved(const glm::dmat4& motion, const std::vector<glm::dvec3>& points) {
    std::vector<glm::dvec3> out;
    for (const glm::dvec3& p : points) out.push_back(glm::dvec3(motion * glm::dvec4(p, 1.0)));
    return out;
}

double largestDifference(const glm::dmat4& a, const glm::dmat4& b) {
    double largest = 0.0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) largest = std::max(largest, std::abs(a[c][r] - b[c][r]));
    return largest;
}

TEST(Registration, ExactPointsHaveZeroFreAndRecoverTheMotion) {
    std::vector<glm::dvec3> moving = implantFiducials();
    RegistrationResult result = registerLandmarks(moved(knownMotion(), moving), moving, RegistrationKind::Rigid);
    // Double rounding of coordinates of a few hundred mm: ~1e-13 mm per
    // operation, a few hundred operations in the SVD; 1e-9 is far above that
    // and far below any real error (a micrometre is 1e-3).
    EXPECT_LT(result.fre, 1e-9);
    for (double residual : result.residuals) EXPECT_LT(residual, 1e-9);
    EXPECT_LT(largestDifference(result.movingToFixed, knownMotion()), 1e-9);
    EXPECT_DOUBLE_EQ(result.scale, 1.0);
}

TEST(Registration, SimilarityRecoversTheScale) {
    std::vector<glm::dvec3> moving = implantFiducials();
    glm::dmat4 motion = glm::scale(knownMotion(), glm::dvec3(1.7));
    RegistrationResult similar = registerLandmarks(moved(motion, moving), moving, RegistrationKind::Similarity);
    EXPECT_NEAR(similar.scale, 1.7, 1e-12);
    EXPECT_LT(similar.fre, 1e-9);
    EXPECT_LT(largestDifference(similar.movingToFixed, motion), 1e-9);
    // A rigid fit cannot take the scale: the residuals show it.
    RegistrationResult rigid = registerLandmarks(moved(motion, moving), moving, RegistrationKind::Rigid);
    EXPECT_GT(rigid.fre, 1.0);
}

TEST(Registration, RefusesFewerThanThreePairsAndUnequalLists) {
    std::vector<glm::dvec3> two = {{0, 0, 0}, {10, 0, 0}};
    EXPECT_THROW(registerLandmarks(two, two, RegistrationKind::Rigid), RegistrationError);
    std::vector<glm::dvec3> three = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
    EXPECT_THROW(registerLandmarks(three, two, RegistrationKind::Rigid), RegistrationError);
    EXPECT_NO_THROW(registerLandmarks(three, three, RegistrationKind::Rigid));
}

TEST(Registration, RefusesNearlyCollinearPoints) {
    // Four points on a 30 mm line, one lifted 0.1 mm off it: the RMS distance
    // from the line is about 0.05 mm against an RMS spread of about 11 mm.
    std::vector<glm::dvec3> line = {{0, 0, 0}, {10, 0, 0}, {20, 0.1, 0}, {30, 0, 0}};
    EXPECT_LT(offLineRatio(line), kMinimumOffLineRatio);
    try {
        registerLandmarks(line, line, RegistrationKind::Rigid);
        FAIL() << "collinear points were registered";
    } catch (const RegistrationError& error) {
        EXPECT_NE(std::string(error.what()).find("collinear"), std::string::npos) << error.what();
    }
    // Only the moving set collinear: refused too.
    std::vector<glm::dvec3> triangle = {{0, 0, 0}, {10, 0, 0}, {20, 15, 0}, {30, 0, 4}};
    EXPECT_THROW(registerLandmarks(triangle, line, RegistrationKind::Rigid), RegistrationError);
    // Lifted 3 mm (RMS ~1.3 mm off the line, ratio ~0.12): accepted.
    std::vector<glm::dvec3> lifted = {{0, 0, 0}, {10, 0, 0}, {20, 3, 0}, {30, 0, 0}};
    EXPECT_GT(offLineRatio(lifted), kMinimumOffLineRatio);
    EXPECT_NO_THROW(registerLandmarks(lifted, lifted, RegistrationKind::Rigid));
}

TEST(Registration, TargetErrorIsTheFleOverNAtTheCentroidAndGrowsAway) {
    // At the centroid every d_k is 0: <TRE^2> = <FLE^2> / N exactly.
    std::vector<glm::dvec3> fiducials = implantFiducials();
    const double fleSquared = 0.25;
    EXPECT_NEAR(expectedTargetError(fiducials, centroid(fiducials), fleSquared),
                std::sqrt(fleSquared / fiducials.size()), 1e-12);
    EXPECT_GT(expectedTargetError(fiducials, centroid(fiducials) + glm::dvec3(0, 0, 100), fleSquared),
              2 * std::sqrt(fleSquared / fiducials.size()));
}

// Gaussian noise of standard deviation sigma on each coordinate of the fixed
// points: <FLE^2> = 3 sigma^2. Over many trials the mean squared TRE at a
// target equals the formula's <TRE^2> (to first order in sigma / size: here
// 0.2 / 30, a relative bias ~1e-4). The TRE vector is Gaussian with covariance
// C, tr C = <TRE^2>: its squared length is a weighted sum of chi-square(1)
// variables of variance 2 tr(C^2) <= 2 (tr C)^2, so the mean of M trials has a
// relative standard deviation at most sqrt(2 / M). Four of those: a chance of
// failure below 1e-4 for this fixed seed's kind of draw.
TEST(Registration, NoisyPointsRecoverTheMotionWithinThePredictedTre) {
    std::vector<glm::dvec3> moving = implantFiducials();
    const glm::dmat4 motion = knownMotion();
    const std::vector<glm::dvec3> exact = moved(motion, moving);
    const double sigma = 0.2;
    const int trials = 4000;
    std::mt19937_64 random(20261214);
    std::normal_distribution<double> noise(0.0, sigma);
    const std::vector<glm::dvec3> targets = {centroid(moving), {60, -40, 30}, {0, 0, 120}};
    for (const glm::dvec3& target : targets) {
        const glm::dvec3 trueTarget(motion * glm::dvec4(target, 1.0));
        double sumTreSquared = 0.0, sumPredictedSquared = 0.0;
        for (int trial = 0; trial < trials; ++trial) {
            std::vector<glm::dvec3> fixed = exact;
            for (glm::dvec3& p : fixed) p += glm::dvec3(noise(random), noise(random), noise(random));
            RegistrationResult result = registerLandmarks(fixed, moving, RegistrationKind::Rigid);
            glm::dvec3 mapped(result.movingToFixed * glm::dvec4(target, 1.0));
            sumTreSquared += glm::dot(mapped - trueTarget, mapped - trueTarget);
            sumPredictedSquared += std::pow(expectedTargetError(result, target), 2);
        }
        const double measured = sumTreSquared / trials;
        const double predicted = std::pow(expectedTargetError(moving, target, 3 * sigma * sigma), 2);
        const double spread = std::sqrt(2.0 / trials);
        EXPECT_NEAR(measured / predicted, 1.0, 4 * spread) << "target " << target.x << ", " << target.y << ", "
                                                           << target.z;
        // The estimate from each trial's FRE: 3N FRE^2 / sigma^2 is
        // chi-square(3N - 6), relative spread sqrt(2 / (3N - 6)) per trial;
        // its mean over M trials is unbiased (eq. 10), spreads by
        // sqrt(2 / ((3N - 6) M)), and differs from the measured mean by at
        // most the sum of the two spreads, four times.
        const double freSpread = std::sqrt(2.0 / ((3.0 * moving.size() - 6.0) * trials));
        EXPECT_NEAR(sumPredictedSquared / trials / measured, 1.0, 4 * (spread + freSpread));
    }
}

}  // namespace
}  // namespace dovetail
