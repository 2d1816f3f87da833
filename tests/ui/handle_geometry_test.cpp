// The handles' geometry and picking (ui/handle_geometry.h).
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>

#include "ui/handle_geometry.h"

namespace dovetail {

// Failures name the part: "ring 2".
void PrintTo(const HandlePart& part, std::ostream* out) {
    const char* kinds[] = {"none", "arrow", "square", "ring"};
    *out << kinds[static_cast<int>(part.kind)] << " " << part.axis;
}

namespace {

// A camera 500 mm in front of the pivot on +z, looking down -z, y up: world x is
// the image's right, world y its up, and the pivot lands on the image's centre.
ScreenView frontView(double distance = 500.0) {
    ScreenView view;
    view.camera.eye = {0.0, 0.0, distance};
    view.camera.center = {0.0, 0.0, 0.0};
    view.camera.up = {0.0, 1.0, 0.0};
    view.camera.fovDegrees = 40.0;
    view.width = 800;
    view.height = 600;
    return view;
}

const glm::dvec2 kCentre(400.0, 300.0);

HandlePart arrow(int axis) { return {HandleKind::Arrow, axis}; }
HandlePart square(int axis) { return {HandleKind::Square, axis}; }
HandlePart ring(int axis) { return {HandleKind::Ring, axis}; }

HandleHit pickAt(const ScreenView& view, const glm::dvec2& offset, const HandleStyle& style = {}) {
    HandleLayout layout = layoutHandles(view, worldFrame(), style);
    return pickHandle(view, layout, kCentre + offset, style);
}

TEST(HandleGeometry, KeepsItsSizeOnScreen) {
    HandleStyle style;
    for (double distance : {200.0, 500.0, 3000.0}) {
        ScreenView view = frontView(distance);
        HandleLayout layout = layoutHandles(view, worldFrame(), style);
        ASSERT_TRUE(layout.visible);
        // In pixels from the pivot: the x arrow's tip, the ring about z's radius.
        glm::dvec2 tip = view.project(layout.arrows[0].tip).pixel - kCentre;
        EXPECT_NEAR(tip.x, style.arrowLengthPixels, 1e-9);
        EXPECT_NEAR(tip.y, 0.0, 1e-9);
        glm::dvec2 ringTop = view.project(layout.rings[2].centre + glm::dvec3(0, layout.rings[2].radius, 0)).pixel;
        EXPECT_NEAR(kCentre.y - ringTop.y, style.ringRadiusPixels, 1e-9);
    }
}

TEST(HandleGeometry, HidesPartsAlongTheLineOfSightOrEdgeOn) {
    HandleLayout layout = layoutHandles(frontView(), worldFrame());
    EXPECT_TRUE(layout.arrows[0].visible);
    EXPECT_TRUE(layout.arrows[1].visible);
    EXPECT_FALSE(layout.arrows[2].visible);  // z points at the eye
    EXPECT_FALSE(layout.squares[0].visible);  // the yz square is seen edge-on
    EXPECT_FALSE(layout.squares[1].visible);
    EXPECT_TRUE(layout.squares[2].visible);
    for (const RingGeometry& r : layout.rings) EXPECT_TRUE(r.visible);
    // A pivot behind the eye shows nothing.
    ScreenView behind = frontView();
    behind.camera.center = {0.0, 0.0, 1000.0};
    EXPECT_FALSE(layoutHandles(behind, worldFrame()).visible);
    EXPECT_EQ(pickHandle(behind, layoutHandles(behind, worldFrame()), kCentre).part.kind, HandleKind::None);
}

TEST(HandleGeometry, PicksTheArrowUnderTheCursor) {
    ScreenView view = frontView();
    HandleHit hit = pickAt(view, {50.0, 2.0});
    EXPECT_EQ(hit.part, arrow(0));
    EXPECT_NEAR(hit.distancePixels, 2.0, 1e-9);
    EXPECT_EQ(pickAt(view, {-2.0, -30.0}).part, arrow(1));  // image y down: -30 is up, along world y
    // The cone is wider than the shaft: 5 pixels beside its base is within it.
    EXPECT_EQ(pickAt(view, {61.0, 5.0}).part, arrow(0));
    EXPECT_EQ(pickAt(view, {61.0, 5.0}).distancePixels, 0.0);
}

TEST(HandleGeometry, MissesAwayFromEveryPart) {
    ScreenView view = frontView();
    // Below right: 60 pixels from both arrows, outside the square (above right),
    // 15 pixels inside the ring about z (100 - 60 sqrt 2).
    HandleHit hit = pickAt(view, {60.0, 60.0});
    EXPECT_EQ(hit.part.kind, HandleKind::None);
    EXPECT_NEAR(hit.distancePixels, 100.0 - 60.0 * std::sqrt(2.0), 0.05);  // the ring's chords: 0.03 pixel
    EXPECT_EQ(pickAt(view, {350.0, 250.0}).part.kind, HandleKind::None);
    // Just beyond the tolerance of the x arrow's shaft.
    EXPECT_EQ(pickAt(view, {30.0, 6.5}).part.kind, HandleKind::None);
    EXPECT_EQ(pickAt(view, {30.0, 5.5}).part, arrow(0));
}

TEST(HandleGeometry, PicksTheSquareInsideAndNearIt) {
    ScreenView view = frontView();
    // The xy square spans 20 to 40 pixels right of the pivot and 20 to 40 up.
    HandleHit inside = pickAt(view, {30.0, -30.0});
    EXPECT_EQ(inside.part, square(2));
    EXPECT_EQ(inside.distancePixels, 0.0);
    HandleHit near = pickAt(view, {30.0, -44.0});
    EXPECT_EQ(near.part, square(2));
    EXPECT_NEAR(near.distancePixels, 4.0, 1e-6);  // perspective squares stay square at the pivot's depth
    EXPECT_EQ(pickAt(view, {30.0, -48.0}).part.kind, HandleKind::None);
}

TEST(HandleGeometry, PicksTheRingOnItsCircle) {
    ScreenView view = frontView();
    // The ring about z faces the eye: a circle of 100 pixels.
    double angle = glm::radians(200.0);
    HandleHit hit = pickAt(view, {100.0 * std::cos(angle), -100.0 * std::sin(angle)});
    EXPECT_EQ(hit.part, ring(2));
    EXPECT_LT(hit.distancePixels, 0.05);
    // The ring about y is seen edge-on: a horizontal line through the pivot, out to 100 pixels and beyond
    // (its near half is closer to the eye); the x arrow covers only 75 pixels of it.
    EXPECT_EQ(pickAt(view, {-90.0, 1.0}).part, ring(1));
}

// Where an arrow and a ring both lie under the cursor the closest wins, and
// within a pixel of a tie the arrow does.
TEST(HandleGeometry, ArrowBeatsRingOnlyWhenTied) {
    ScreenView view = frontView();
    // The edge-on ring about x lies exactly along the y arrow.
    EXPECT_EQ(pickAt(view, {0.0, -50.0}).part, arrow(1));
    EXPECT_EQ(pickAt(view, {3.0, -50.0}).part, arrow(1));
    // Past the arrow's tip (75 pixels) only the ring is there.
    EXPECT_EQ(pickAt(view, {0.0, -90.0}).part, ring(0));

    // Rings smaller than the arrows cross them: the ring about z meets the x arrow's cone at 70 pixels.
    HandleStyle style;
    style.ringRadiusPixels = 70.0;
    // 0.5 pixel off the axis: inside the cone (distance 0), 0.002 from the ring: a tie, the arrow wins.
    EXPECT_EQ(pickAt(view, {70.0, 0.5}, style).part, arrow(0));
    // 2.5 pixels off: 0.5 from the cone's side, 0.045 from the ring: closer, but within the pixel of a tie.
    EXPECT_EQ(pickAt(view, {70.0, 2.5}, style).part, arrow(0));
    // 5 pixels off: 3 from the cone's side (its radius there is 2), 0.18 from the ring: the ring is closer.
    HandleHit hit = pickAt(view, {70.0, 5.0}, style);
    EXPECT_EQ(hit.part, ring(2));
    EXPECT_NEAR(hit.distancePixels, std::hypot(70.0, 5.0) - 70.0, 0.05);
}

// In an oblique view every part is found where it is drawn.
TEST(HandleGeometry, PicksEachPartInAnObliqueView) {
    ScreenView view;
    view.camera.eye = {420.0, 310.0, 560.0};
    view.camera.center = {30.0, -20.0, 10.0};
    view.camera.up = {0.0, 0.0, 1.0};
    view.camera.fovDegrees = 35.0;
    view.width = 700;
    view.height = 500;
    AxisFrame frame{{30.0, -20.0, 10.0}, glm::dmat3(1.0)};
    HandleLayout layout = layoutHandles(view, frame);
    for (int i = 0; i < 3; ++i) {
        ASSERT_TRUE(layout.arrows[i].visible && layout.squares[i].visible);
        glm::dvec3 onShaft = 0.25 * layout.arrows[i].start + 0.75 * layout.arrows[i].coneBase;
        EXPECT_EQ(pickHandle(view, layout, view.project(onShaft).pixel).part, arrow(i)) << i;
        glm::dvec3 squareCentre(0.0);
        for (const glm::dvec3& corner : layout.squares[i].corners) squareCentre += 0.25 * corner;
        EXPECT_EQ(pickHandle(view, layout, view.project(squareCentre).pixel).part, square(i)) << i;
    }
    // A point of each ring away from where the others and the arrows cross it.
    for (int i = 0; i < 3; ++i) {
        glm::dvec3 u = frame.axis((i + 1) % 3), v = frame.axis((i + 2) % 3);
        glm::dvec3 onRing = frame.origin + layout.rings[i].radius * (std::cos(2.2) * u + std::sin(2.2) * v);
        HandleHit hit = pickHandle(view, layout, view.project(onRing).pixel);
        EXPECT_EQ(hit.part, ring(i)) << i;
        EXPECT_LT(hit.distancePixels, 0.05);
    }
}

}  // namespace
}  // namespace dovetail
