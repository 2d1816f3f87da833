#include "render/frame_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "render/shown_objects.h"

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

// Window depth n / d (perspective) or (f - d) / (f - n) (orthographic): the near
// plane at 1, the far one at 0. A float depth buffer holds 1/d with a
// relative precision of 2^-24 at every depth, where the conventional mapping,
// 1 - n/d, spends its digits on the 1 and leaves millimetres at a metre when
// the near plane is fitted close to the eye (docs/design.md).
glm::dmat4 reversedPerspective(double fovY, double aspect, double nearDepth, double farDepth) {
    double focal = 1.0 / std::tan(0.5 * fovY);
    glm::dmat4 m(0.0);
    m[0][0] = focal / aspect;
    m[1][1] = focal;
    m[2][2] = nearDepth / (farDepth - nearDepth);  // z_clip = m22 z_eye + m32, w_clip = -z_eye
    m[3][2] = nearDepth * farDepth / (farDepth - nearDepth);
    m[2][3] = -1.0;
    return m;
}

glm::dmat4 reversedOrthographic(double halfWidth, double halfHeight, double nearDepth, double farDepth) {
    glm::dmat4 m(1.0);
    m[0][0] = 1.0 / halfWidth;
    m[1][1] = 1.0 / halfHeight;
    m[2][2] = 1.0 / (farDepth - nearDepth);
    m[3][2] = farDepth / (farDepth - nearDepth);
    return m;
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
    // What is not drawn does not move the planes: a scene renders as it would without it.
    for (const Volume& volume : scene.volumes)
        if (contributes(volume))
            for (const glm::dvec3& corner : volume.worldCorners()) include(corner);
    for (const Mesh& mesh : scene.meshes) {
        if (mesh.positions.empty() || !drawn(mesh)) continue;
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
        view.projection = reversedOrthographic(h * aspect, h, view.nearDepth, view.farDepth);
    } else {
        view.farDepth = std::max(high * 1.01 + 1e-3, 1e-2);
        // Behind the eye is cut: the near plane stays a small fraction of far.
        view.nearDepth = std::max(low * 0.99, view.farDepth * 1e-5);
        view.projection = reversedPerspective(glm::radians(scene.camera.fovDegrees), aspect, view.nearDepth,
                                              view.farDepth);
    }
    return view;
}

}  // namespace dovetail
