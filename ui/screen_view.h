#pragma once
// The camera and the size of the image it renders, as the viewer's handles and
// camera controls see it: window pixels (top-left origin, pixel centres at +0.5,
// the rendered image's own pixels, not the window's screen coordinates on a
// scaled display) to rays and back, by the definition the renderers share
// (scene/view_ray.h).
#include "scene/view_ray.h"

namespace dovetail {

struct ScreenView {
    Camera camera;
    int width = 1;
    int height = 1;

    Ray ray(const glm::dvec2& pixel) const { return pixelRay(camera, width, height, pixel.x, pixel.y); }
    PixelPoint project(const glm::dvec3& world) const { return projectToPixel(camera, width, height, world); }
    double millimetresPerPixel(double depth) const { return dovetail::millimetresPerPixel(camera, height, depth); }
    // Unit direction from the eye towards a point (the view direction in orthographic).
    glm::dvec3 lineOfSight(const glm::dvec3& world) const {
        if (camera.projection == Projection::Orthographic) return camera.viewDirection();
        return glm::normalize(world - camera.eye);
    }
};

}  // namespace dovetail
