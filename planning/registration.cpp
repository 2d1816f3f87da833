#include "planning/registration.h"

#include <cmath>
#include <sstream>

#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace dovetail {
namespace {

Eigen::Matrix3Xd columns(const std::vector<glm::dvec3>& points) {
    Eigen::Matrix3Xd matrix(3, points.size());
    for (size_t k = 0; k < points.size(); ++k) matrix.col(k) << points[k].x, points[k].y, points[k].z;
    return matrix;
}

// The covariance of the points about their centroid (1/N): its eigenvectors
// are the principal axes, ascending eigenvalues.
Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principalAxes(const std::vector<glm::dvec3>& points) {
    Eigen::Matrix3Xd matrix = columns(points);
    Eigen::Vector3d mean = matrix.rowwise().mean();
    Eigen::Matrix3Xd centred = matrix.colwise() - mean;
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(centred * centred.transpose() / double(points.size()));
}

void refuseNearlyCollinear(const std::vector<glm::dvec3>& points, const char* which) {
    double ratio = offLineRatio(points);
    if (!(ratio >= kMinimumOffLineRatio)) {
        std::ostringstream message;
        message << "the " << which << " points are nearly collinear: their RMS distance from their best-fit line is "
                << ratio << " of their RMS spread along it (at least " << kMinimumOffLineRatio
                << " is needed to fix the rotation about the line)";
        throw RegistrationError(message.str());
    }
}

}  // namespace

glm::dvec3 centroid(const std::vector<glm::dvec3>& points) {
    glm::dvec3 sum(0.0);
    for (const glm::dvec3& p : points) sum += p;
    return points.empty() ? sum : sum / double(points.size());
}

double offLineRatio(const std::vector<glm::dvec3>& points) {
    if (points.size() < 2) return 0.0;
    Eigen::Vector3d eigenvalues = principalAxes(points).eigenvalues().cwiseMax(0.0);
    if (!(eigenvalues[2] > 0.0)) return 0.0;  // every point the same
    return std::sqrt((eigenvalues[0] + eigenvalues[1]) / eigenvalues[2]);
}

RegistrationResult registerLandmarks(const std::vector<glm::dvec3>& fixed, const std::vector<glm::dvec3>& moving,
                                     RegistrationKind kind) {
    if (fixed.size() != moving.size())
        throw RegistrationError("the fixed and moving lists differ in length (" + std::to_string(fixed.size()) +
                                " and " + std::to_string(moving.size()) + " points): pair k is fixed[k] and moving[k]");
    if (fixed.size() < 3)
        throw RegistrationError("a registration needs at least 3 landmark pairs, there are " +
                                std::to_string(fixed.size()));
    refuseNearlyCollinear(fixed, "fixed");
    refuseNearlyCollinear(moving, "moving");

    const bool similarity = kind == RegistrationKind::Similarity;
    Eigen::Matrix4d transform = Eigen::umeyama(columns(moving), columns(fixed), similarity);
    RegistrationResult result;
    result.kind = kind;
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row) result.movingToFixed[column][row] = transform(row, column);
    result.scale = similarity ? transform.block<3, 3>(0, 0).col(0).norm() : 1.0;
    double sumSquares = 0.0;
    for (size_t k = 0; k < fixed.size(); ++k) {
        glm::dvec3 mapped(result.movingToFixed * glm::dvec4(moving[k], 1.0));
        result.residuals.push_back(glm::length(mapped - fixed[k]));
        sumSquares += result.residuals.back() * result.residuals.back();
    }
    const double n = double(fixed.size());
    result.fre = std::sqrt(sumSquares / n);
    // <FRE^2> = (1 - 2/N) <FLE^2> for a rigid fit (Fitzpatrick et al. 1998,
    // eq. 10): the fit absorbs 6 of the 3N degrees of freedom of the
    // localisation errors; a similarity fit absorbs 7, so (1 - 7/(3N)).
    const double absorbed = similarity ? 7.0 : 6.0;
    result.fleSquared = sumSquares / n / (1.0 - absorbed / (3.0 * n));
    result.moving = moving;
    result.fixed = fixed;
    return result;
}

double expectedTargetError(const std::vector<glm::dvec3>& movingFiducials, const glm::dvec3& target,
                           double fleSquared) {
    auto axes = principalAxes(movingFiducials);
    const glm::dvec3 mean = centroid(movingFiducials);
    const Eigen::Vector3d offset(target.x - mean.x, target.y - mean.y, target.z - mean.z);
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d axis = axes.eigenvectors().col(k);
        // Squared distance from axis k: the part of the offset across it.
        const double targetSquared = offset.squaredNorm() - std::pow(offset.dot(axis), 2);
        double fiducialSquared = 0.0;
        for (const glm::dvec3& p : movingFiducials) {
            const Eigen::Vector3d q(p.x - mean.x, p.y - mean.y, p.z - mean.z);
            fiducialSquared += q.squaredNorm() - std::pow(q.dot(axis), 2);
        }
        fiducialSquared /= double(movingFiducials.size());
        sum += std::max(targetSquared, 0.0) / fiducialSquared;
    }
    const double n = double(movingFiducials.size());
    return std::sqrt(fleSquared / n * (1.0 + sum / 3.0));
}

double expectedTargetError(const RegistrationResult& result, const glm::dvec3& target) {
    return expectedTargetError(result.moving, target, result.fleSquared);
}

}  // namespace dovetail
