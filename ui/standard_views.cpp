#include "ui/standard_views.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dovetail {

namespace {

// The margin around the scene's sphere in a framed view.
constexpr double kFrameMargin = 1.05;

}  // namespace

AxisFrame scenePatientFrame(const Scene& scene) {
    return scene.volumes.empty() ? worldFrame() : patientFrame(scene.volumes.front());
}

std::vector<glm::dvec3> sceneCorners(const Scene& scene) {
    std::vector<glm::dvec3> corners;
    for (const Volume& volume : scene.volumes)
        for (const glm::dvec3& corner : volume.worldCorners()) corners.push_back(corner);
    for (const Mesh& mesh : scene.meshes) {
        if (mesh.positions.empty()) continue;
        glm::dvec3 low(std::numeric_limits<double>::max()), high(-std::numeric_limits<double>::max());
        for (const glm::dvec3& p : mesh.positions) {
            low = glm::min(low, p);
            high = glm::max(high, p);
        }
        for (int i = 0; i < 8; ++i) {
            glm::dvec3 corner((i & 1) ? high.x : low.x, (i & 2) ? high.y : low.y, (i & 4) ? high.z : low.z);
            corners.push_back(glm::dvec3(mesh.transform * glm::dvec4(corner, 1.0)));
        }
    }
    return corners;
}

bool sceneSphere(const Scene& scene, glm::dvec3& centre, double& radius) {
    std::vector<glm::dvec3> corners = sceneCorners(scene);
    if (corners.empty()) return false;
    glm::dvec3 low = corners[0], high = corners[0];
    for (const glm::dvec3& p : corners) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    centre = 0.5 * (low + high);
    radius = 0.0;
    for (const glm::dvec3& p : corners) radius = std::max(radius, glm::length(p - centre));
    return true;
}

void frameScene(Camera& camera, const Scene& scene, int width, int height) {
    glm::dvec3 centre;
    double sceneRadius;
    if (!sceneSphere(scene, centre, sceneRadius)) return;
    const glm::dvec3 forward = camera.viewDirection();
    const double radius = std::max(sceneRadius, 1e-3) * kFrameMargin;
    const double aspect = static_cast<double>(width) / height;
    camera.center = centre;
    double distance;
    if (camera.projection == Projection::Orthographic) {
        camera.orthoHeight = 2.0 * radius / std::min(1.0, aspect);
        distance = 3.0 * radius;  // outside the scene; the renderer fits near and far
    } else {
        double halfVertical = 0.5 * glm::radians(camera.fovDegrees);
        double halfHorizontal = std::atan(std::tan(halfVertical) * aspect);
        // A sphere of radius r at distance D subtends a half angle asin(r / D).
        distance = radius / std::sin(std::min(halfVertical, halfHorizontal));
    }
    camera.eye = camera.center - forward * distance;
}

void setStandardView(Camera& camera, const Scene& scene, StandardView view, int width, int height) {
    const AxisFrame patient = scenePatientFrame(scene);
    const glm::dvec3 left = patient.axis(0), posterior = patient.axis(1), superior = patient.axis(2);
    glm::dvec3 forward, up = superior;
    switch (view) {
    case StandardView::Anterior: forward = posterior; break;
    case StandardView::Posterior: forward = -posterior; break;
    case StandardView::Left: forward = -left; break;
    case StandardView::Right: forward = left; break;
    case StandardView::Superior: forward = -superior; up = -posterior; break;
    case StandardView::Inferior: forward = superior; up = -posterior; break;
    }
    double distance = glm::length(camera.eye - camera.center);
    camera.eye = camera.center - forward * distance;
    camera.up = up;
    frameScene(camera, scene, width, height);
}

void resetCamera(Camera& camera, const Scene& scene, int width, int height) {
    setStandardView(camera, scene, StandardView::Anterior, width, height);
}

std::array<OrientationLetter, 6> orientationMarker(const Camera& camera, const AxisFrame& patient) {
    const EyeFrame eye = eyeFrame(camera);
    const char letters[6] = {'L', 'R', 'P', 'A', 'S', 'I'};
    std::array<OrientationLetter, 6> marker;
    for (int i = 0; i < 6; ++i) {
        glm::dvec3 direction = patient.axis(i / 2) * (i % 2 == 0 ? 1.0 : -1.0);
        marker[i] = {letters[i], {glm::dot(direction, eye.right), -glm::dot(direction, eye.up)},
                     -glm::dot(direction, eye.forward)};
    }
    return marker;
}

}  // namespace dovetail
