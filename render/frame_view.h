#pragma once
// Camera matrices for one frame. Everything the GPU sees is in eye coordinates,
// computed in double on the CPU, so scenes far from the world origin (DICOM
// patient space) keep full float precision near the camera.
#include <glm/glm.hpp>

#include "scene/scene.h"

namespace dovetail {

struct FrameView {
    glm::dmat4 eyeFromWorld{1.0};  // GL convention: the camera looks down -z
    // Reversed depth: window depth 1 at the near plane, 0 at the far one, for
    // glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) and GL_GREATER.
    glm::dmat4 projection{1.0};
    double nearDepth = 0.1;
    double farDepth = 1000.0;
    bool orthographic = false;
    int width = 1;
    int height = 1;

    // Depth in front of the eye (positive ahead) of a world point.
    double depth(const glm::dvec3& world) const {
        return -(eyeFromWorld * glm::dvec4(world, 1.0)).z;
    }
};

glm::dmat4 reversedPerspective(double fovY, double aspect, double nearDepth, double farDepth);
glm::dmat4 reversedOrthographic(double halfWidth, double halfHeight, double nearDepth, double farDepth);

// Near and far planes are fitted around every volume and mesh the frame draws
// (shown_objects.h).
FrameView makeFrameView(const Scene& scene, int width, int height);

// The eight corners of a mesh's bounding box in world space.
void meshWorldCorners(const Mesh& mesh, glm::dvec3 corners[8]);
// The same for a box [low, high] in a frame that `transform` places in the world.
void boxWorldCorners(const glm::dvec3& low, const glm::dvec3& high, const glm::dmat4& transform, glm::dvec3 corners[8]);

}  // namespace dovetail
