#pragma once
// Dragging a handle part (ui/handle_geometry.h): the mesh's new transform from
// the cursor, GL-free (tests/ui/handle_drag_test.cpp).
//
// - Arrow: translation along the axis by the change of the closest-approach
//   parameter between the cursor's ray and the axis line (so the grabbed point
//   of the axis stays under the cursor, however the axis is foreshortened).
// - Square: translation by the change of the ray's hit on the square's plane,
//   in the plane's two axes.
// - Ring: rotation about the axis through the pivot by the angle, about that
//   axis, from the start hit to the current hit on the ring's plane. A ring
//   seen within 11.5 degrees of edge-on (its plane's hits are ill conditioned)
//   turns instead by the cursor's angle about the pivot on screen,
//   counterclockwise positive when the axis points at the viewer.
//
// Snapping rounds the total amount since the drag began (each translation
// component in the frame's axes, or the angle) to its step, so a drag moves
// the mesh by whole steps from where it started. Every result is computed
// from the transform at the start, never accumulated from the previous event.
#include "ui/handle_geometry.h"

namespace dovetail {

struct Snapping {
    bool enabled = true;  // the toggle
    double stepMm = 1.0;
    double stepDegrees = 5.0;
};

struct DragResult {
    glm::dmat4 transform{1.0};       // the mesh's new transform (world from mesh)
    glm::dvec3 translationMm{0.0};   // in the handle frame's axes, since the start
    double angleDegrees = 0.0;       // about the ring's axis, since the start
    bool cursorUsable = true;        // false: this cursor gave no answer, the last result is kept
};

class HandleDrag {
public:
    // `frame` is the handle frame (origin: the pivot) at the start;
    // `transformAtStart` the mesh's transform then.
    HandleDrag(HandlePart part, const AxisFrame& frame, const glm::dmat4& transformAtStart, const ScreenView& view,
               const glm::dvec2& startPixel);

    // `snapSuspended`: the modifier key is held. The camera must not change
    // during a drag (the start is kept in its terms).
    DragResult update(const glm::dvec2& pixel, const Snapping& snapping, bool snapSuspended = false);

    HandlePart part() const { return part_; }
    bool turnsOnScreen() const { return turnsOnScreen_; }  // a ring seen edge-on

private:
    bool axisParameter(const Ray& ray, double& parameter) const;
    bool planeHit(const Ray& ray, const glm::dvec3& normal, glm::dvec3& hit) const;
    bool rawAngle(const glm::dvec2& pixel, double& radians) const;
    DragResult translated(const glm::dvec3& amountInFrame) const;
    DragResult rotated(double radians) const;

    HandlePart part_;
    AxisFrame frame_;
    glm::dmat4 start_;
    ScreenView view_;
    glm::dvec2 startPixel_;
    bool turnsOnScreen_ = false;
    bool startUsable_ = false;
    double startParameter_ = 0.0;  // arrow
    glm::dvec3 startHit_{0.0};     // square, ring
    double totalRadians_ = 0.0;    // ring, unwrapped past a half turn
    DragResult last_;
};

// Arrow keys: a step along the image's right (left, right keys) or up (up,
// down keys) direction, taken along whichever of the frame's axes is nearest
// it (with its sign), as a world translation to apply before the transform.
enum class NudgeKey { Left, Right, Up, Down };
glm::dvec3 nudgeTranslation(const Camera& camera, const AxisFrame& frame, NudgeKey key, double stepMm);

}  // namespace dovetail
