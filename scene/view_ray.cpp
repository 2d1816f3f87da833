#include "scene/view_ray.h"

#include <cmath>

namespace dovetail {

// The expressions are those the reference renderer always used, in the same
// order, so its images are bit for bit unchanged by sharing them.
Ray pixelRay(const Camera& camera, int width, int height, double pixelX, double pixelY) {
    const EyeFrame frame = eyeFrame(camera);
    const double w = width, h = height;
    double nx = 2.0 * pixelX / w - 1.0, ny = 1.0 - 2.0 * pixelY / h;
    Ray ray;
    if (camera.projection == Projection::Orthographic) {
        double halfHeight = 0.5 * camera.orthoHeight, halfWidth = halfHeight * w / h;
        ray.origin = frame.eye + frame.right * (nx * halfWidth) + frame.up * (ny * halfHeight);
        ray.direction = frame.forward;
    } else {
        double tanHalf = std::tan(glm::radians(camera.fovDegrees) * 0.5);
        ray.origin = frame.eye;
        ray.direction = glm::normalize(frame.forward + frame.right * (nx * tanHalf * w / h) + frame.up * (ny * tanHalf));
    }
    return ray;
}

PixelPoint projectToPixel(const Camera& camera, int width, int height, const glm::dvec3& world) {
    const EyeFrame frame = eyeFrame(camera);
    const double w = width, h = height;
    glm::dvec3 offset = world - frame.eye;
    double depth = glm::dot(offset, frame.forward);
    double halfHeight = camera.projection == Projection::Orthographic
                            ? 0.5 * camera.orthoHeight
                            : depth * std::tan(glm::radians(camera.fovDegrees) * 0.5);
    double halfWidth = halfHeight * w / h;
    double nx = glm::dot(offset, frame.right) / halfWidth, ny = glm::dot(offset, frame.up) / halfHeight;
    return {{(nx + 1.0) * 0.5 * w, (1.0 - ny) * 0.5 * h}, depth};
}

double millimetresPerPixel(const Camera& camera, int height, double depth) {
    if (camera.projection == Projection::Orthographic) return camera.orthoHeight / height;
    return 2.0 * depth * std::tan(glm::radians(camera.fovDegrees) * 0.5) / height;
}

}  // namespace dovetail
