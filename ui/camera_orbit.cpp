#include "ui/camera_orbit.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/view_ray.h"

namespace dovetail {

void orbitCamera(Camera& camera, double dxPixels, double dyPixels) {
    EyeFrame frame = eyeFrame(camera);
    const double radiansPerPixel = 0.005;
    glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), -dxPixels * radiansPerPixel, frame.up);
    turn = glm::rotate(turn, -dyPixels * radiansPerPixel, frame.right);
    glm::dvec3 offset = camera.eye - camera.center;
    camera.eye = camera.center + glm::dvec3(turn * glm::dvec4(offset, 0.0));
    camera.up = glm::normalize(glm::dvec3(turn * glm::dvec4(frame.up, 0.0)));
}

void zoomCamera(Camera& camera, double wheelSteps) {
    double factor = std::clamp(1.0 - 0.1 * wheelSteps, 0.2, 5.0);
    camera.eye = camera.center + (camera.eye - camera.center) * factor;
    if (camera.projection == Projection::Orthographic) camera.orthoHeight *= factor;
}

void panCamera(Camera& camera, int imageHeight, double dxPixels, double dyPixels) {
    EyeFrame frame = eyeFrame(camera);
    double mm = millimetresPerPixel(camera, imageHeight, frame.depth(camera.center));
    // The scene follows the cursor, so the camera moves the other way (image y is down).
    glm::dvec3 shift = frame.right * (-dxPixels * mm) + frame.up * (dyPixels * mm);
    camera.eye += shift;
    camera.center += shift;
}

}  // namespace dovetail
