#include "ui/handle_drag.h"

#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace dovetail {

namespace {

// sin(11.5 degrees), as the handles hide squares (handle_geometry.h).
constexpr double kEdgeOnRing = 0.2;

double snapped(double amount, double step, bool snap) {
    return snap && step > 0.0 ? std::round(amount / step) * step : amount;
}

}  // namespace

HandleDrag::HandleDrag(HandlePart part, const AxisFrame& frame, const glm::dmat4& transformAtStart,
                       const ScreenView& view, const glm::dvec2& startPixel)
    : part_(part), frame_(frame), start_(transformAtStart), view_(view), startPixel_(startPixel) {
    last_.transform = start_;
    const Ray ray = view_.ray(startPixel);
    const glm::dvec3 axis = frame_.axis(part_.axis);
    switch (part_.kind) {
    case HandleKind::Arrow: startUsable_ = axisParameter(ray, startParameter_); break;
    case HandleKind::Square: startUsable_ = planeHit(ray, axis, startHit_); break;
    case HandleKind::Ring:
        turnsOnScreen_ = std::abs(glm::dot(axis, view_.lineOfSight(frame_.origin))) < kEdgeOnRing;
        startUsable_ = turnsOnScreen_ || planeHit(ray, axis, startHit_);
        break;
    case HandleKind::None: break;
    }
}

// s of the axis point pivot + s axis nearest the ray (d, a unit, w = o - p):
// minimising |w + t d - s a|^2 gives s = (a.w - (a.d)(d.w)) / (1 - (a.d)^2),
// t = s (a.d) - d.w. A ray along the axis, or nearest it behind the eye, has none.
bool HandleDrag::axisParameter(const Ray& ray, double& parameter) const {
    const glm::dvec3 a = frame_.axis(part_.axis), w = ray.origin - frame_.origin;
    double b = glm::dot(a, ray.direction), denominator = 1.0 - b * b;
    if (!(denominator > 1e-12)) return false;
    double s = (glm::dot(a, w) - b * glm::dot(ray.direction, w)) / denominator;
    double t = s * b - glm::dot(ray.direction, w);
    if (!(t > 0.0) || !std::isfinite(s)) return false;
    parameter = s;
    return true;
}

bool HandleDrag::planeHit(const Ray& ray, const glm::dvec3& normal, glm::dvec3& hit) const {
    double facing = glm::dot(ray.direction, normal);
    if (std::abs(facing) < 1e-12) return false;
    double t = glm::dot(frame_.origin - ray.origin, normal) / facing;
    if (!(t > 0.0) || !std::isfinite(t)) return false;
    hit = ray.at(t);
    return true;
}

// The angle from the start to this cursor about the ring's axis, in (-pi, pi].
bool HandleDrag::rawAngle(const glm::dvec2& pixel, double& radians) const {
    const glm::dvec3 axis = frame_.axis(part_.axis);
    if (turnsOnScreen_) {
        PixelPoint centre = view_.project(frame_.origin);
        // Image y points down: flip it so that counterclockwise is positive.
        glm::dvec2 from = startPixel_ - centre.pixel, to = pixel - centre.pixel;
        from.y = -from.y;
        to.y = -to.y;
        if (glm::length(from) == 0.0 || glm::length(to) == 0.0) return false;
        double screenAngle = std::atan2(from.x * to.y - from.y * to.x, glm::dot(from, to));
        bool towardViewer = glm::dot(axis, view_.lineOfSight(frame_.origin)) <= 0.0;
        radians = towardViewer ? screenAngle : -screenAngle;
        return true;
    }
    glm::dvec3 hit;
    if (!planeHit(view_.ray(pixel), axis, hit)) return false;
    glm::dvec3 from = startHit_ - frame_.origin, to = hit - frame_.origin;
    if (glm::length(from) == 0.0 || glm::length(to) == 0.0) return false;
    radians = std::atan2(glm::dot(glm::cross(from, to), axis), glm::dot(from, to));
    return true;
}

DragResult HandleDrag::translated(const glm::dvec3& amountInFrame) const {
    DragResult result;
    result.translationMm = amountInFrame;
    result.transform = glm::translate(glm::dmat4(1.0), frame_.axes * amountInFrame) * start_;
    return result;
}

DragResult HandleDrag::rotated(double radians) const {
    DragResult result;
    result.angleDegrees = glm::degrees(radians);
    const glm::dvec3 pivot = frame_.origin;
    glm::dmat4 turn = glm::translate(glm::dmat4(1.0), pivot);
    turn = glm::rotate(turn, radians, frame_.axis(part_.axis));
    turn = glm::translate(turn, -pivot);
    result.transform = turn * start_;
    return result;
}

DragResult HandleDrag::update(const glm::dvec2& pixel, const Snapping& snapping, bool snapSuspended) {
    const bool snap = snapping.enabled && !snapSuspended;
    DragResult result;
    bool usable = startUsable_;
    switch (part_.kind) {
    case HandleKind::Arrow: {
        double parameter = 0.0;
        usable = usable && axisParameter(view_.ray(pixel), parameter);
        if (!usable) break;
        glm::dvec3 amount(0.0);
        amount[part_.axis] = snapped(parameter - startParameter_, snapping.stepMm, snap);
        result = translated(amount);
        break;
    }
    case HandleKind::Square: {
        glm::dvec3 hit;
        usable = usable && planeHit(view_.ray(pixel), frame_.axis(part_.axis), hit);
        if (!usable) break;
        glm::dvec3 amount = glm::transpose(frame_.axes) * (hit - startHit_);
        amount[part_.axis] = 0.0;  // the hit is on the plane; this only drops rounding
        for (int i = 0; i < 3; ++i) amount[i] = snapped(amount[i], snapping.stepMm, snap);
        result = translated(amount);
        break;
    }
    case HandleKind::Ring: {
        double radians = 0.0;
        usable = usable && rawAngle(pixel, radians);
        if (!usable) break;
        // Unwrap: the turn of whole circles nearest the last total.
        const double fullTurn = 2.0 * glm::pi<double>();
        totalRadians_ = radians + fullTurn * std::round((totalRadians_ - radians) / fullTurn);
        result = rotated(glm::radians(snapped(glm::degrees(totalRadians_), snapping.stepDegrees, snap)));
        break;
    }
    case HandleKind::None: usable = false; break;
    }
    if (!usable) {
        DragResult kept = last_;
        kept.cursorUsable = false;
        return kept;
    }
    last_ = result;
    return result;
}

glm::dvec3 nudgeTranslation(const Camera& camera, const AxisFrame& frame, NudgeKey key, double stepMm) {
    EyeFrame eye = eyeFrame(camera);
    glm::dvec3 wanted = key == NudgeKey::Left    ? -eye.right
                        : key == NudgeKey::Right ? eye.right
                        : key == NudgeKey::Up    ? eye.up
                                                 : -eye.up;
    int nearest = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(glm::dot(frame.axis(i), wanted)) > std::abs(glm::dot(frame.axis(nearest), wanted))) nearest = i;
    double sign = glm::dot(frame.axis(nearest), wanted) < 0.0 ? -1.0 : 1.0;
    return frame.axis(nearest) * (sign * stepMm);
}

}  // namespace dovetail
