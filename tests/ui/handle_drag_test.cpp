// Dragging the handles (ui/handle_drag.h): closed forms at a known camera.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "ui/handle_drag.h"

namespace dovetail {
namespace {

// Double rounding of O(1e3) mm through a few dozen operations: ~1e-12; 1e-9 is
// far above it and far below a wrong formula (a pixel is 0.6 mm here).
constexpr double kTolerance = 1e-9;

constexpr double kDistance = 500.0, kFovDegrees = 40.0;
constexpr int kWidth = 800, kHeight = 600;
const glm::dvec2 kCentre(400.0, 300.0);

// The eye on +z looking at the origin: world x right, y up, the origin at the image's centre.
ScreenView frontView() {
    ScreenView view;
    view.camera.eye = {0.0, 0.0, kDistance};
    view.camera.up = {0.0, 1.0, 0.0};
    view.camera.fovDegrees = kFovDegrees;
    view.width = kWidth;
    view.height = kHeight;
    return view;
}

// One pixel at the pivot's depth D: 2 D tan(F / 2) / H mm.
const double kMmPerPixel = 2.0 * kDistance * std::tan(glm::radians(kFovDegrees) / 2.0) / kHeight;

const Snapping kNoSnapping{false, 1.0, 5.0};

void expectMatrixNear(const glm::dmat4& actual, const glm::dmat4& expected, double tolerance) {
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row)
            EXPECT_NEAR(actual[column][row], expected[column][row], tolerance) << "[" << column << "][" << row << "]";
}

glm::dvec3 origin(const glm::dmat4& transform) { return glm::dvec3(transform[3]); }

TEST(HandleDrag, ArrowMovesByThePixelsMillimetresAtThePivotsDepth) {
    const glm::dmat4 start = glm::translate(glm::dmat4(1.0), {0.3, 0.0, 0.0});
    for (int pixels : {57, -23, 200}) {
        HandleDrag drag({HandleKind::Arrow, 0}, worldFrame(), start, frontView(), kCentre + glm::dvec2(30.0, 0.0));
        // On the image's middle row the ray meets the x axis: the closest-approach
        // parameter is exactly the pixels' millimetres.
        glm::dvec2 to = kCentre + glm::dvec2(30.0 + pixels, 0.0);
        DragResult free = drag.update(to, kNoSnapping);
        EXPECT_TRUE(free.cursorUsable);
        EXPECT_NEAR(free.translationMm.x, pixels * kMmPerPixel, kTolerance);
        EXPECT_LT(glm::length(origin(free.transform) - glm::dvec3(0.3 + pixels * kMmPerPixel, 0.0, 0.0)), kTolerance);
        // Snapped: whole millimetres from where the mesh was (0.3), not onto a grid.
        DragResult snapped = drag.update(to, Snapping{});
        EXPECT_NEAR(snapped.translationMm.x, std::round(pixels * kMmPerPixel), kTolerance);
        EXPECT_NEAR(origin(snapped.transform).x, 0.3 + std::round(pixels * kMmPerPixel), kTolerance);
        // The modifier key suspends snapping for the drag.
        EXPECT_NEAR(drag.update(to, Snapping{}, true).translationMm.x, pixels * kMmPerPixel, kTolerance);
    }
}

// Off the axis the ray's nearest point of the axis is not the cursor's
// projection on it: with the cursor u mm right and v mm up at depth D, the
// closest-approach parameter is u D^2 / (D^2 + v^2) (from s = (a.w - (a.d)(d.w)) / (1 - (a.d)^2)).
TEST(HandleDrag, ArrowFollowsTheClosestApproachNotTheScreenDistance) {
    HandleDrag drag({HandleKind::Arrow, 0}, worldFrame(), glm::dmat4(1.0), frontView(), kCentre);
    double u = 60.0 * kMmPerPixel, v = 150.0 * kMmPerPixel;
    DragResult result = drag.update(kCentre + glm::dvec2(60.0, -150.0), kNoSnapping);
    EXPECT_NEAR(result.translationMm.x, u * kDistance * kDistance / (kDistance * kDistance + v * v), kTolerance);
    EXPECT_GT(std::abs(result.translationMm.x - u), 1.0);  // the screen distance would be a millimetre off
    EXPECT_EQ(result.translationMm.y, 0.0);
    EXPECT_EQ(result.translationMm.z, 0.0);
}

// An axis leaning towards the eye, a = (c, 0, c) with c = 1 / sqrt 2: the ray
// through u mm right of the centre, eye + t (u, 0, -D), meets it at
// s = u D / ((u + D) c); the drag moves by s(u1) - s(u0).
TEST(HandleDrag, ForeshortenedArrowKeepsTheGrabbedPointUnderTheCursor) {
    const double c = 1.0 / std::sqrt(2.0);
    AxisFrame frame{glm::dvec3(0.0), glm::dmat3(glm::dvec3(c, 0, c), glm::dvec3(0, 1, 0), glm::dvec3(-c, 0, c))};
    auto along = [&](double u) { return u * kDistance / ((u + kDistance) * c); };
    HandleDrag drag({HandleKind::Arrow, 0}, frame, glm::dmat4(1.0), frontView(), kCentre + glm::dvec2(20.0, 0.0));
    DragResult result = drag.update(kCentre + glm::dvec2(70.0, 0.0), kNoSnapping);
    double expected = along(70.0 * kMmPerPixel) - along(20.0 * kMmPerPixel);
    EXPECT_NEAR(result.translationMm.x, expected, kTolerance);
    EXPECT_LT(glm::length(origin(result.transform) - frame.axis(0) * expected), kTolerance);
    // The grabbed point of the axis moved with it and projects under the cursor.
    glm::dvec3 grabbed = frame.axis(0) * along(20.0 * kMmPerPixel);
    glm::dvec2 now = frontView().project(grabbed + frame.axis(0) * result.translationMm.x).pixel;
    EXPECT_NEAR(now.x, kCentre.x + 70.0, kTolerance);
    EXPECT_NEAR(now.y, kCentre.y, kTolerance);
}

TEST(HandleDrag, SquareFacingTheEyeMovesByThePixelsMillimetres) {
    HandleDrag drag({HandleKind::Square, 2}, worldFrame(), glm::dmat4(1.0), frontView(), kCentre + glm::dvec2(30.0, -30.0));
    DragResult free = drag.update(kCentre + glm::dvec2(30.0 + 41.0, -30.0 + 17.0), kNoSnapping);
    // Right in the image is +x, down is -y.
    EXPECT_NEAR(free.translationMm.x, 41.0 * kMmPerPixel, kTolerance);
    EXPECT_NEAR(free.translationMm.y, -17.0 * kMmPerPixel, kTolerance);
    EXPECT_EQ(free.translationMm.z, 0.0);
    DragResult snapped = drag.update(kCentre + glm::dvec2(30.0 + 41.0, -30.0 + 17.0), Snapping{true, 2.0, 5.0});
    EXPECT_NEAR(snapped.translationMm.x, 2.0 * std::round(41.0 * kMmPerPixel / 2.0), kTolerance);
    EXPECT_NEAR(snapped.translationMm.y, -2.0 * std::round(17.0 * kMmPerPixel / 2.0), kTolerance);
}

// Seen from above at a slant: the point of the plane grabbed at the start
// follows the cursor exactly (the ray's hit on the plane, not a screen offset).
TEST(HandleDrag, SlantedSquareKeepsTheGrabbedPointUnderTheCursor) {
    ScreenView view = frontView();
    view.camera.eye = {80.0, -400.0, 260.0};
    view.camera.center = {10.0, 20.0, 5.0};
    view.camera.up = {0.0, 0.0, 1.0};
    AxisFrame frame{{10.0, 20.0, 5.0}, glm::dmat3(1.0)};
    glm::dvec2 startPixel = view.project(frame.origin + glm::dvec3(9.0, 7.0, 0.0)).pixel;
    HandleDrag drag({HandleKind::Square, 2}, frame, glm::dmat4(1.0), view, startPixel);
    glm::dvec2 cursor = startPixel + glm::dvec2(-85.0, 60.0);
    DragResult result = drag.update(cursor, kNoSnapping);
    glm::dvec3 grabbed = frame.origin + glm::dvec3(9.0, 7.0, 0.0) + result.translationMm;
    EXPECT_LT(glm::length(view.project(grabbed).pixel - cursor), kTolerance);
    EXPECT_EQ(result.translationMm.z, 0.0);
}

// Facing the eye, the ring's plane hits are at the pivot's depth: the angle on
// the plane is the angle on screen, counterclockwise positive about +z (towards the eye).
TEST(HandleDrag, RingTurnsByTheAngleDragged) {
    const double radius = 100.0;
    auto onRing = [&](double degrees) {
        double a = glm::radians(degrees);
        return kCentre + radius * glm::dvec2(std::cos(a), -std::sin(a));
    };
    const glm::dmat4 start = glm::translate(glm::dmat4(1.0), {50.0, 0.0, 0.0});
    HandleDrag drag({HandleKind::Ring, 2}, worldFrame(), start, frontView(), onRing(10.0));
    EXPECT_FALSE(drag.turnsOnScreen());
    DragResult free = drag.update(onRing(10.0 + 37.0), kNoSnapping);
    EXPECT_NEAR(free.angleDegrees, 37.0, kTolerance);
    expectMatrixNear(free.transform, glm::rotate(glm::dmat4(1.0), glm::radians(37.0), {0, 0, 1}) * start, kTolerance);
    // Snapped to 5 degrees from the start.
    EXPECT_NEAR(drag.update(onRing(10.0 + 37.0), Snapping{}).angleDegrees, 35.0, kTolerance);
    // A quarter turn carries the mesh's origin from +x to +y about the pivot.
    EXPECT_LT(glm::length(origin(drag.update(onRing(100.0), kNoSnapping).transform) - glm::dvec3(0, 50, 0)), kTolerance);
}

TEST(HandleDrag, RingTurnsAboutThePivot) {
    ScreenView view = frontView();
    view.camera.eye = {20.0, 0.0, kDistance};
    view.camera.center = {20.0, 0.0, 0.0};
    AxisFrame frame{{20.0, 0.0, 0.0}, glm::dmat3(1.0)};
    HandleDrag drag({HandleKind::Ring, 2}, frame, glm::dmat4(1.0), view, kCentre + glm::dvec2(100.0, 0.0));
    DragResult half = drag.update(kCentre + glm::dvec2(-100.0, -1e-9), kNoSnapping);
    EXPECT_NEAR(half.angleDegrees, 180.0, 1e-6);
    // The mesh's origin, 20 mm left of the pivot, ends 20 mm right of it.
    EXPECT_LT(glm::length(origin(half.transform) - glm::dvec3(40.0, 0.0, 0.0)), 1e-6);
}

TEST(HandleDrag, RingTurnsPastHalfATurn) {
    HandleDrag drag({HandleKind::Ring, 2}, worldFrame(), glm::dmat4(1.0), frontView(), kCentre + glm::dvec2(100.0, 0.0));
    DragResult result;
    for (int degrees = 30; degrees <= 270; degrees += 30) {
        double a = glm::radians(double(degrees));
        result = drag.update(kCentre + 100.0 * glm::dvec2(std::cos(a), -std::sin(a)), kNoSnapping);
    }
    EXPECT_NEAR(result.angleDegrees, 270.0, kTolerance);  // not -90
    // And back the other way past the start.
    for (int degrees = 240; degrees >= -200; degrees -= 30) {
        double a = glm::radians(double(degrees));
        result = drag.update(kCentre + 100.0 * glm::dvec2(std::cos(a), -std::sin(a)), kNoSnapping);
    }
    EXPECT_NEAR(result.angleDegrees, -180.0, kTolerance);
}

// The ring about x is seen edge-on from the front: it turns by the cursor's
// angle about the pivot on screen. A quarter turn clockwise on screen (from up
// to right) is -90 degrees about x; x is across the line of sight, counted as
// pointing at the viewer.
TEST(HandleDrag, EdgeOnRingTurnsByTheScreenAngle) {
    HandleDrag drag({HandleKind::Ring, 0}, worldFrame(), glm::dmat4(1.0), frontView(), kCentre + glm::dvec2(0.0, -50.0));
    EXPECT_TRUE(drag.turnsOnScreen());
    DragResult result = drag.update(kCentre + glm::dvec2(80.0, 0.0), kNoSnapping);
    EXPECT_TRUE(result.cursorUsable);
    EXPECT_NEAR(result.angleDegrees, -90.0, kTolerance);
    expectMatrixNear(result.transform, glm::rotate(glm::dmat4(1.0), glm::radians(-90.0), {1, 0, 0}), kTolerance);
}

// Either side of the edge-on limit (11.5 degrees), dragging counterclockwise on
// screen turns positively about an axis pointing at the viewer, so the sense
// does not flip when the fallback takes over.
TEST(HandleDrag, RingSenseIsTheSameEitherSideOfTheEdgeOnFallback) {
    for (double tilt : {5.0, 20.0}) {
        // The ring's axis: x turned towards the eye by `tilt` degrees.
        double t = glm::radians(tilt);
        glm::dvec3 axis(std::cos(t), 0.0, std::sin(t));
        AxisFrame frame{glm::dvec3(0.0), glm::dmat3(axis, glm::dvec3(0, 1, 0), glm::cross(axis, glm::dvec3(0, 1, 0)))};
        HandleDrag drag({HandleKind::Ring, 0}, frame, glm::dmat4(1.0), frontView(), kCentre + glm::dvec2(0.0, -60.0));
        EXPECT_EQ(drag.turnsOnScreen(), tilt < 11.5) << tilt;
        // Up to up-left: counterclockwise on screen.
        DragResult result = drag.update(kCentre + glm::dvec2(-30.0, -60.0), kNoSnapping);
        EXPECT_GT(result.angleDegrees, 0.0) << tilt;
    }
}

// Snapping rounds the total since the start: five events of 0.4 mm each end at
// 2 mm (rounding each event's step would never move).
TEST(HandleDrag, SnapsTheTotalNotEachEvent) {
    HandleDrag drag({HandleKind::Arrow, 0}, worldFrame(), glm::dmat4(1.0), frontView(), kCentre);
    double pixelsPerStep = 0.4 / kMmPerPixel;
    DragResult result;
    for (int event = 1; event <= 5; ++event) result = drag.update(kCentre + glm::dvec2(event * pixelsPerStep, 0.0), Snapping{});
    EXPECT_NEAR(result.translationMm.x, 2.0, kTolerance);
}

// Every result is made from the start: after any path, the start pixel gives the start transform.
TEST(HandleDrag, ReturnsExactlyToTheStart) {
    const glm::dmat4 start = glm::rotate(glm::translate(glm::dmat4(1.0), {3.0, -4.0, 5.0}), 0.7, {0.0, 0.6, 0.8});
    std::mt19937 random(5);
    std::uniform_real_distribution<double> jitter(-120.0, 120.0);
    for (HandlePart part : {HandlePart{HandleKind::Arrow, 1}, HandlePart{HandleKind::Square, 2}, HandlePart{HandleKind::Ring, 2}}) {
        glm::dvec2 startPixel = kCentre + glm::dvec2(35.0, -35.0);
        HandleDrag drag(part, worldFrame(), start, frontView(), startPixel);
        for (int event = 0; event < 1000; ++event) drag.update(startPixel + glm::dvec2(jitter(random), jitter(random)), kNoSnapping);
        expectMatrixNear(drag.update(startPixel, kNoSnapping).transform, start, 1e-12);
    }
}

// A cursor whose ray misses the square's plane (above the horizon) keeps the last result.
TEST(HandleDrag, UnusableCursorKeepsTheLastResult) {
    ScreenView view = frontView();
    view.camera.eye = {0.0, -500.0, 134.0};  // 15 degrees above the ground plane z = 0
    view.camera.up = {0.0, 0.0, 1.0};
    HandleDrag drag({HandleKind::Square, 2}, worldFrame(), glm::dmat4(1.0), view, kCentre);
    DragResult good = drag.update(kCentre + glm::dvec2(10.0, 10.0), kNoSnapping);
    ASSERT_TRUE(good.cursorUsable);
    DragResult sky = drag.update({400.0, 0.0}, kNoSnapping);  // the top row looks 5 degrees above the horizon
    EXPECT_FALSE(sky.cursorUsable);
    expectMatrixNear(sky.transform, good.transform, 0.0);
}

TEST(HandleDrag, ArrowKeysNudgeAlongTheNearestAxis) {
    Camera camera = frontView().camera;
    EXPECT_LT(glm::length(nudgeTranslation(camera, worldFrame(), NudgeKey::Right, 1.0) - glm::dvec3(1, 0, 0)), kTolerance);
    EXPECT_LT(glm::length(nudgeTranslation(camera, worldFrame(), NudgeKey::Up, 1.0) - glm::dvec3(0, 1, 0)), kTolerance);
    EXPECT_LT(glm::length(nudgeTranslation(camera, worldFrame(), NudgeKey::Down, 0.5) - glm::dvec3(0, -0.5, 0)), kTolerance);
    // Frame turned 30 degrees about z: its x is nearest the image's right (cos 30 > sin 30).
    glm::dmat3 turned30 = glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(30.0), {0, 0, 1}));
    AxisFrame frame30{glm::dvec3(0.0), turned30};
    EXPECT_LT(glm::length(nudgeTranslation(camera, frame30, NudgeKey::Left, 1.0) + turned30[0]), kTolerance);
    // Turned 60 degrees: its y, (-sin 60, cos 60), is nearest the image's left.
    glm::dmat3 turned60 = glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(60.0), {0, 0, 1}));
    AxisFrame frame60{glm::dvec3(0.0), turned60};
    EXPECT_LT(glm::length(nudgeTranslation(camera, frame60, NudgeKey::Left, 1.0) - turned60[1]), kTolerance);
}

}  // namespace
}  // namespace dovetail
