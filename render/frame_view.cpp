#include "render/frame_view.h"

#include <algorithm>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

namespace dovetail {

void boxWorldCorners(const glm::dvec3& low, const glm::dvec3& high, const glm::dmat4& transform, glm::dvec3 corners[8]) {
    for (int i = 0; i < 8; ++i) {
        glm::dvec3 corner((i & 1) ? high.x : low.x, (i & 2) ? high.y : low.y, (i & 4) ? high.z : low.z);
        corners[i] = glm::dvec3(transform * glm::dvec4(corner, 1.0));
    }
}

void meshWorldCorners(const Mesh& mesh, glm::dvec3 corners[8]) {
    glm::dvec3 low(std::numeric_limits<double>::max()), high(-std::numeric_limits<double>::max());
    for (const glm::dvec3& p : mesh.positions) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    boxWorldCorners(low, high, mesh.transform, corners);
}

FrameView makeFrameView(const Scene& scene, int width, int height) {
    FrameView view;
    view.width = width;
    view.height = height;
    EyeFrame frame = eyeFrame(scene.camera);
    view.eyeFromWorld = glm::lookAt(frame.eye, frame.eye + frame.forward, frame.up);

    double low = std::numeric_limits<double>::max(), high = -low;
    auto include = [&](const glm::dvec3& p) {
        double d = view.depth(p);
        low = std::min(low, d);
        high = std::max(high, d);
    };
    for (const Volume& volume : scene.volumes)
        for (const glm::dvec3& corner : volume.worldCorners()) include(corner);
    for (const Mesh& mesh : scene.meshes) {
        if (mesh.positions.empty()) continue;
        glm::dvec3 corners[8];
        meshWorldCorners(mesh, corners);
        for (const glm::dvec3& corner : corners) include(corner);
    }
    if (low > high) {  // an empty scene
        low = 1.0;
        high = 100.0;
    }
    double range = std::max(high - low, 1e-3);
    double aspect = static_cast<double>(width) / height;
    if (scene.camera.projection == Projection::Orthographic) {
        view.orthographic = true;
        view.nearDepth = low - 0.01 * range - 1e-3;
        view.farDepth = high + 0.01 * range + 1e-3;
        double h = 0.5 * scene.camera.orthoHeight;
        view.projection = glm::ortho(-h * aspect, h * aspect, -h, h, view.nearDepth, view.farDepth);
    } else {
        view.farDepth = std::max(high * 1.01 + 1e-3, 1e-2);
        // Behind the eye is cut: the near plane stays a small fraction of far.
        view.nearDepth = std::max(low * 0.99, view.farDepth * 1e-5);
        view.projection = glm::perspective(glm::radians(scene.camera.fovDegrees), aspect,
                                           view.nearDepth, view.farDepth);
    }
    return view;
}

}  // namespace dovetail
