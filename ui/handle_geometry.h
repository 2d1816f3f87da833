#pragma once
// The transform handles of the selected mesh, as geometry for one view, and
// picking them under the cursor (GL-free; tests/ui/handle_geometry_test.cpp).
//
// About a pivot, along the three axes of a frame (ui/axis_frames.h): three
// arrows (a shaft and a cone) translate along an axis, three squares translate
// in the plane of two axes, three rings rotate about an axis. Sizes are given in
// pixels and turned into millimetres at the pivot's depth, so the handles keep
// their size on screen however far the camera is.
//
// Picking is done in the image, in pixels: each part is projected and the
// cursor's distance to it measured (a ring as a polyline of 128 segments, whose
// chords stray from the circle by R (1 - cos(pi / 128)) = 3e-4 R: 0.03 pixel at
// 100 pixels). Within the tolerance the closest part wins; parts whose distances
// are within `tiePixels` of the closest are a tie, won by arrows, then squares,
// then rings (a ring seen edge-on lies along an arrow). Arrows nearly along the
// line of sight and squares nearly edge-on are hidden: a drag along them is ill
// conditioned (a pixel would move the mesh metres).
#include <array>
#include <vector>

#include "ui/axis_frames.h"
#include "ui/screen_view.h"

namespace dovetail {

enum class HandleKind { None, Arrow, Square, Ring };

// Arrow: along `axis`. Square: in the plane normal to `axis` (the square of
// axis 2 moves in x and y). Ring: about `axis`.
struct HandlePart {
    HandleKind kind = HandleKind::None;
    int axis = 0;
    bool operator==(const HandlePart&) const = default;
};

struct HandleStyle {
    double arrowLengthPixels = 75.0;  // to the cone's tip
    double coneLengthPixels = 15.0;
    double coneRadiusPixels = 6.0;
    double squareNearPixels = 20.0;   // a square spans [near, far] along both its axes
    double squareFarPixels = 40.0;
    double ringRadiusPixels = 100.0;  // outside the arrows: they cross only when a ring is seen edge-on
    double pickTolerancePixels = 6.0;
    double tiePixels = 1.0;
    // Hidden below these shares of their full projected size (11.5 degrees from
    // the line of sight, or from edge-on).
    double hideArrowBelow = 0.2;
    double hideSquareBelow = 0.2;
};

struct ArrowGeometry {
    glm::dvec3 start, coneBase, tip;
    double coneRadius;
    bool visible;
};
struct SquareGeometry {
    std::array<glm::dvec3, 4> corners;  // in order around the square
    bool visible;
};
struct RingGeometry {
    glm::dvec3 centre, axis;
    double radius;
    bool visible;
};

// The handles in world coordinates, for one view.
struct HandleLayout {
    bool visible = false;  // false when the pivot is not in front of the eye
    AxisFrame frame;       // origin: the pivot
    double millimetresPerPixel = 1.0;
    std::array<ArrowGeometry, 3> arrows;
    std::array<SquareGeometry, 3> squares;
    std::array<RingGeometry, 3> rings;
};

HandleLayout layoutHandles(const ScreenView& view, const AxisFrame& pivotAndAxes, const HandleStyle& style = {});

// Points around a ring, the first repeated at the end, for drawing and picking.
std::vector<glm::dvec3> ringPolyline(const RingGeometry& ring, int segments = 128);

struct HandleHit {
    HandlePart part;          // kind None: nothing within the tolerance
    double distancePixels;    // from the cursor to the part
};

HandleHit pickHandle(const ScreenView& view, const HandleLayout& layout, const glm::dvec2& cursorPixel,
                     const HandleStyle& style = {});

}  // namespace dovetail
