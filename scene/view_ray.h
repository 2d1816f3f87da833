#pragma once
// The one definition of how a camera maps window pixels to rays, shared by the
// CPU reference renderer (which traces these rays) and the viewer (which picks
// with them). It is the projection of the GL renderer (render/frame_view.cpp:
// glm::lookAt on the eye frame, glm::perspective or glm::ortho with the image's
// aspect), written out per pixel.
//
// Pixel coordinates are continuous, origin at the top-left corner of the image,
// x to the right, y down: pixel (i, j) covers [i, i + 1) x [j, j + 1), its
// centre is (i + 0.5, j + 0.5). Row 0 is the top row, as in scene/image.h.
#include <glm/glm.hpp>

#include "scene/camera.h"

namespace dovetail {

struct Ray {
    glm::dvec3 origin;     // the eye (perspective) or a point of the eye plane (orthographic)
    glm::dvec3 direction;  // unit length
    glm::dvec3 at(double t) const { return origin + direction * t; }
};

// The ray through the continuous pixel position (pixelX, pixelY) of a
// width x height image.
Ray pixelRay(const Camera& camera, int width, int height, double pixelX, double pixelY);

// The inverse: where a world point lands, and its depth in front of the eye
// along the view direction (not positive: behind the eye, pixel meaningless).
struct PixelPoint {
    glm::dvec2 pixel;
    double depth;
};
PixelPoint projectToPixel(const Camera& camera, int width, int height, const glm::dvec3& world);

// Millimetres one pixel spans at a depth in front of the eye, in the image
// plane: 2 depth tan(fov / 2) / height in perspective, orthoHeight / height in
// orthographic.
double millimetresPerPixel(const Camera& camera, int height, double depth);

}  // namespace dovetail
