#include "ui/axis_frames.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/transform.h"

namespace dovetail {

namespace {

glm::dvec3 anyPerpendicular(const glm::dvec3& unit) {
    glm::dvec3 other = std::abs(unit.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(unit, other));
}

}  // namespace

glm::dmat4 AxisFrame::worldFromFrame() const {
    glm::dmat4 m(axes);
    m[3] = glm::dvec4(origin, 1.0);
    return m;
}

glm::dmat3 orthonormalAxes(const glm::dmat3& linear) {
    glm::dvec3 x = linear[0];
    double xLength = glm::length(x);
    x = xLength > 0.0 && std::isfinite(xLength) ? x / xLength : glm::dvec3(1, 0, 0);
    glm::dvec3 y = linear[1] - glm::dot(linear[1], x) * x;
    double yLength = glm::length(y);
    // A y within rounding of x's line has no direction of its own left.
    if (!(yLength > 1e-12 * glm::length(linear[1])) || !std::isfinite(yLength)) y = anyPerpendicular(x);
    else y /= yLength;
    return glm::dmat3(x, y, glm::cross(x, y));
}

AxisFrame worldFrame() { return AxisFrame{}; }

AxisFrame meshLocalFrame(const glm::dmat4& meshTransform) {
    return AxisFrame{glm::dvec3(meshTransform[3]), orthonormalAxes(glm::dmat3(meshTransform))};
}

AxisFrame patientFrame(const Volume& volume) {
    return AxisFrame{glm::dvec3(volume.transform[3]), orthonormalAxes(glm::dmat3(volume.transform))};
}

glm::dvec3 meshCentre(const Mesh& mesh) {
    if (mesh.positions.empty()) return glm::dvec3(mesh.transform[3]);
    glm::dvec3 low(std::numeric_limits<double>::max()), high(-std::numeric_limits<double>::max());
    for (const glm::dvec3& p : mesh.positions) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    return glm::dvec3(mesh.transform * glm::dvec4(0.5 * (low + high), 1.0));
}

// R = Rz(c) Ry(b) Rx(a) has row 2 = (-sin b, cos b sin a, cos b cos a) and
// column 0 = cos b (cos c, sin c, .); glm indexes [column][row].
glm::dvec3 eulerDegreesFromRotation(const glm::dmat3& r) {
    double cosB = std::hypot(r[0][0], r[0][1]);
    double b = std::atan2(-r[0][2], cosB);
    double a, c;
    if (cosB > 1e-12) {
        a = std::atan2(r[1][2], r[2][2]);
        c = std::atan2(r[0][1], r[0][0]);
    } else {  // gimbal lock: only a - c (b = 90) or a + c (b = -90) is defined; a = 0
        a = 0.0;
        c = std::atan2(-r[1][0], r[1][1]);
    }
    return glm::degrees(glm::dvec3(a, b, c));
}

glm::dmat3 rotationFromEulerDegrees(const glm::dvec3& degrees) {
    return glm::dmat3(composeTransform(glm::dvec3(0.0), degrees, glm::dvec3(1.0)));
}

Pose poseInFrame(const glm::dmat4& meshTransform, const AxisFrame& frame) {
    glm::dmat3 frameToWorld = frame.axes;
    glm::dmat3 worldToFrame = glm::transpose(frameToWorld);
    glm::dmat3 rotation = orthonormalAxes(glm::dmat3(meshTransform));
    Pose pose;
    pose.positionMm = worldToFrame * (glm::dvec3(meshTransform[3]) - frame.origin);
    pose.rotationDegrees = eulerDegreesFromRotation(worldToFrame * rotation);
    return pose;
}

glm::dmat4 transformWithPose(const glm::dmat4& meshTransform, const Pose& pose, const AxisFrame& frame) {
    glm::dmat3 linear(meshTransform);
    // What follows the rotation: linear = rotation * rest.
    glm::dmat3 rest = glm::transpose(orthonormalAxes(linear)) * linear;
    glm::dmat4 result(frame.axes * rotationFromEulerDegrees(pose.rotationDegrees) * rest);
    result[3] = glm::dvec4(frame.origin + frame.axes * pose.positionMm, 1.0);
    return result;
}

}  // namespace dovetail
