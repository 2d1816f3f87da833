#pragma once
#include <glm/glm.hpp>

namespace dovetail {

enum class Projection { Perspective, Orthographic };

struct Camera {
    glm::dvec3 eye{0.0, 0.0, 100.0};
    glm::dvec3 center{0.0, 0.0, 0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    Projection projection = Projection::Perspective;
    double fovDegrees = 45.0;     // vertical, perspective only
    double orthoHeight = 100.0;   // mm visible vertically, orthographic only

    bool operator==(const Camera&) const = default;

    glm::dvec3 viewDirection() const;  // unit vector from eye towards center
};

// An orthonormal eye frame: right, up and forward (the view direction).
struct EyeFrame {
    glm::dvec3 right, up, forward;
    glm::dvec3 eye;
    // Distance of p in front of the eye along the view direction.
    double depth(const glm::dvec3& p) const { return glm::dot(p - eye, forward); }
};

EyeFrame eyeFrame(const Camera& camera);

}  // namespace dovetail
