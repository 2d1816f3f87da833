#include "ui/handle_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/constants.hpp>

namespace dovetail {

namespace {

// Distance from p to the segment [a, b] in the image, and where along it (0 at a).
double segmentDistance(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, double& along) {
    glm::dvec2 ab = b - a;
    double lengthSquared = glm::dot(ab, ab);
    along = lengthSquared > 0.0 ? std::clamp(glm::dot(p - a, ab) / lengthSquared, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + along * ab));
}

double cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

// Projects points; false when one is not in front of the eye.
template <size_t N>
bool projectAll(const ScreenView& view, const std::array<glm::dvec3, N>& world, std::array<glm::dvec2, N>& pixels) {
    for (size_t i = 0; i < N; ++i) {
        PixelPoint p = view.project(world[i]);
        if (!(p.depth > 0.0)) return false;
        pixels[i] = p.pixel;
    }
    return true;
}

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double arrowDistance(const ScreenView& view, const ArrowGeometry& arrow, const HandleStyle& style,
                     const glm::dvec2& cursor) {
    std::array<glm::dvec2, 3> p;
    if (!projectAll(view, std::array<glm::dvec3, 3>{arrow.start, arrow.coneBase, arrow.tip}, p)) return kInfinity;
    double along;
    double shaft = segmentDistance(cursor, p[0], p[1], along);
    // The cone as seen side-on: a triangle narrowing from its base to the tip.
    double coneAxis = segmentDistance(cursor, p[1], p[2], along);
    double cone = std::max(0.0, coneAxis - style.coneRadiusPixels * (1.0 - along));
    return std::min(shaft, cone);
}

double squareDistance(const ScreenView& view, const SquareGeometry& square, const glm::dvec2& cursor) {
    std::array<glm::dvec2, 4> p;
    if (!projectAll(view, square.corners, p)) return kInfinity;
    // A planar convex quad in front of the eye projects to a convex quad.
    int positive = 0, negative = 0;
    double nearest = kInfinity, along;
    for (int i = 0; i < 4; ++i) {
        const glm::dvec2 &a = p[i], &b = p[(i + 1) % 4];
        double side = cross2(b - a, cursor - a);
        positive += side > 0.0;
        negative += side < 0.0;
        nearest = std::min(nearest, segmentDistance(cursor, a, b, along));
    }
    return positive == 0 || negative == 0 ? 0.0 : nearest;
}

double ringDistance(const ScreenView& view, const RingGeometry& ring, const glm::dvec2& cursor) {
    std::vector<glm::dvec3> points = ringPolyline(ring);
    double nearest = kInfinity, along;
    glm::dvec2 previous{};
    for (size_t i = 0; i < points.size(); ++i) {
        PixelPoint p = view.project(points[i]);
        if (!(p.depth > 0.0)) return kInfinity;
        if (i > 0) nearest = std::min(nearest, segmentDistance(cursor, previous, p.pixel, along));
        previous = p.pixel;
    }
    return nearest;
}

}  // namespace

HandleLayout layoutHandles(const ScreenView& view, const AxisFrame& pivotAndAxes, const HandleStyle& style) {
    HandleLayout layout;
    layout.frame = pivotAndAxes;
    const glm::dvec3 pivot = pivotAndAxes.origin;
    double depth = view.project(pivot).depth;
    layout.visible = depth > 0.0;
    if (!layout.visible) return layout;
    const double mm = view.millimetresPerPixel(depth);
    layout.millimetresPerPixel = mm;
    const glm::dvec3 sight = view.lineOfSight(pivot);
    for (int i = 0; i < 3; ++i) {
        const glm::dvec3 axis = pivotAndAxes.axis(i);
        const glm::dvec3 u = pivotAndAxes.axis((i + 1) % 3), v = pivotAndAxes.axis((i + 2) % 3);
        double alongSight = std::abs(glm::dot(axis, sight));

        ArrowGeometry& arrow = layout.arrows[i];
        arrow.start = pivot;
        arrow.tip = pivot + axis * (style.arrowLengthPixels * mm);
        arrow.coneBase = pivot + axis * ((style.arrowLengthPixels - style.coneLengthPixels) * mm);
        arrow.coneRadius = style.coneRadiusPixels * mm;
        arrow.visible = std::sqrt(std::max(0.0, 1.0 - alongSight * alongSight)) >= style.hideArrowBelow;

        SquareGeometry& square = layout.squares[i];
        const double near = style.squareNearPixels * mm, far = style.squareFarPixels * mm;
        square.corners = {pivot + u * near + v * near, pivot + u * far + v * near, pivot + u * far + v * far,
                          pivot + u * near + v * far};
        square.visible = alongSight >= style.hideSquareBelow;

        layout.rings[i] = RingGeometry{pivot, axis, style.ringRadiusPixels * mm, true};
    }
    return layout;
}

std::vector<glm::dvec3> ringPolyline(const RingGeometry& ring, int segments) {
    // Two unit vectors spanning the ring's plane.
    glm::dvec3 other = std::abs(ring.axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    glm::dvec3 u = glm::normalize(glm::cross(ring.axis, other)), v = glm::cross(ring.axis, u);
    std::vector<glm::dvec3> points(segments + 1);
    for (int k = 0; k <= segments; ++k) {
        double angle = 2.0 * glm::pi<double>() * (k % segments) / segments;
        points[k] = ring.centre + ring.radius * (std::cos(angle) * u + std::sin(angle) * v);
    }
    return points;
}

HandleHit pickHandle(const ScreenView& view, const HandleLayout& layout, const glm::dvec2& cursorPixel,
                     const HandleStyle& style) {
    struct Candidate {
        HandlePart part;
        double distance;
    };
    std::vector<Candidate> candidates;
    if (!layout.visible) return {{}, kInfinity};
    for (int i = 0; i < 3; ++i) {
        if (layout.arrows[i].visible)
            candidates.push_back({{HandleKind::Arrow, i}, arrowDistance(view, layout.arrows[i], style, cursorPixel)});
        if (layout.squares[i].visible)
            candidates.push_back({{HandleKind::Square, i}, squareDistance(view, layout.squares[i], cursorPixel)});
        if (layout.rings[i].visible)
            candidates.push_back({{HandleKind::Ring, i}, ringDistance(view, layout.rings[i], cursorPixel)});
    }
    double closest = kInfinity;
    for (const Candidate& c : candidates) closest = std::min(closest, c.distance);
    if (!(closest <= style.pickTolerancePixels)) return {{}, closest};
    // HandleKind's order is the priority in a tie: arrows, squares, rings.
    const Candidate* best = nullptr;
    for (const Candidate& c : candidates) {
        if (c.distance > closest + style.tiePixels || c.distance > style.pickTolerancePixels) continue;
        if (!best || c.part.kind < best->part.kind || (c.part.kind == best->part.kind && c.distance < best->distance))
            best = &c;
    }
    return {best->part, best->distance};
}

}  // namespace dovetail
