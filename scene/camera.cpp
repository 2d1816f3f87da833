#include "scene/camera.h"

#include <cmath>

namespace dovetail {

glm::dvec3 Camera::viewDirection() const { return glm::normalize(center - eye); }

EyeFrame eyeFrame(const Camera& camera) {
    EyeFrame frame;
    frame.eye = camera.eye;
    frame.forward = camera.viewDirection();
    glm::dvec3 right = glm::cross(frame.forward, camera.up);
    if (glm::length(right) < 1e-12) {
        // up parallel to the view direction: pick any perpendicular axis
        right = glm::cross(frame.forward, std::abs(frame.forward.x) < 0.9 ? glm::dvec3(1, 0, 0)
                                                                         : glm::dvec3(0, 1, 0));
    }
    frame.right = glm::normalize(right);
    frame.up = glm::cross(frame.right, frame.forward);
    return frame;
}

}  // namespace dovetail
