#pragma once
// Landmark registration: the rigid (or similarity) transform that maps a
// mesh's moving points onto the fixed points picked on the patient, by the
// SVD method of Umeyama (1991) through Eigen::umeyama, with its errors:
//   FRE   the fiducial registration error, the RMS of the pairs' residuals;
//   TRE   the expected target registration error at a point, from the
//         fiducials' configuration and the FRE (Fitzpatrick, West and Maurer,
//         "Predicting error in rigid-body point-based registration", IEEE TMI
//         17(5), 1998).
// Points in millimetres; pair k is fixed[k] and moving[k].
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace dovetail {

// The fit refused: fewer than three pairs, lists of different lengths, or
// points too nearly on one line (the message gives the measure and the limit).
class RegistrationError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

enum class RegistrationKind { Rigid, Similarity };

// The fiducials off their best-fit line: the RMS distance of the points from
// their principal axis, sqrt(l2 + l3), over their RMS spread along it,
// sqrt(l1) (l1 >= l2 >= l3 the eigenvalues of their covariance). Under this a
// set is refused as nearly collinear: the rotation about the line is then
// decided by the noise, and the TRE's d1 / f1 term grows as its inverse
// square (a point 100 mm off the line of fiducials 1% spread: TRE ~ 100x FLE).
constexpr double kMinimumOffLineRatio = 0.01;
double offLineRatio(const std::vector<glm::dvec3>& points);

struct RegistrationResult {
    RegistrationKind kind = RegistrationKind::Rigid;
    glm::dmat4 movingToFixed{1.0};  // maps moving[k] near fixed[k]
    double scale = 1.0;             // 1 for a rigid fit
    std::vector<double> residuals;  // |movingToFixed * moving[k] - fixed[k]|, mm
    double fre = 0.0;               // RMS of the residuals, mm
    // The fiducial localisation error <FLE^2> the FRE implies (mm^2).
    double fleSquared = 0.0;
    std::vector<glm::dvec3> moving;  // the moving points, for targetError
    std::vector<glm::dvec3> fixed;
};

// Throws RegistrationError, naming the problem.
RegistrationResult registerLandmarks(const std::vector<glm::dvec3>& fixed, const std::vector<glm::dvec3>& moving,
                                     RegistrationKind kind);

// The expected RMS target registration error (mm, in the fixed frame) at
// `target`, a point of the moving frame, for a localisation error <FLE^2>:
//   <TRE^2(r)> ~= (<FLE^2> / N) (1 + (1/3) sum_k d_k^2 / f_k^2),
// d_k the target's distance from the fiducials' principal axis k, f_k the
// fiducials' RMS distance from it (Fitzpatrick, West and Maurer 1998, eq. 46).
double expectedTargetError(const std::vector<glm::dvec3>& movingFiducials, const glm::dvec3& target,
                           double fleSquared);
// The same with the <FLE^2> the fit's FRE implies, in the fixed frame's mm.
double expectedTargetError(const RegistrationResult& result, const glm::dvec3& target);

glm::dvec3 centroid(const std::vector<glm::dvec3>& points);

}  // namespace dovetail
