#pragma once
// The frames a pose is shown in and handles are aligned to, and the absolute
// pose of a mesh in one of them (GL-free; tests/ui/axis_frames_test.cpp).
//
// Frames: the world's axes; the mesh's own axes (its transform's columns,
// orthonormalised); a volume's patient axes. Every reader fills a volume in
// DICOM patient coordinates, LPS (+x to the patient's left, +y posterior, +z
// superior; docs/medical-data.md): its index-to-local matrix maps voxels into
// LPS, and the volume's `transform` places LPS in the world. So the patient
// frame in the world is that transform (origin and orthonormalised rotation),
// not indexToWorld, whose columns are the voxel axes (for NIfTI's RAS data the
// x and y voxel axes point to the patient's right and front).
//
// Pose: position in mm of the mesh's origin, and rotation as Euler angles in
// degrees, in the scene file's convention (scene/transform.h): R = Rz * Ry * Rx,
// rotations about the frame's fixed x, then y, then z axes. In the world frame
// the pose of a mesh placed by {"translate": t, "rotate_deg": r} is (t, r).
// Whatever the transform holds after the rotation (scale, shear, a mirror) is
// kept as it is when a pose is set.
#include <glm/glm.hpp>

#include "scene/mesh.h"
#include "scene/volume.h"

namespace dovetail {

// A rigid frame: origin and orthonormal right-handed axes (the columns).
struct AxisFrame {
    glm::dvec3 origin{0.0};
    glm::dmat3 axes{1.0};

    glm::dmat4 worldFromFrame() const;
    glm::dvec3 axis(int i) const { return axes[i]; }
};

enum class FrameChoice { World, MeshLocal, VolumePatient };

// Gram-Schmidt on the columns: x kept in direction, y made perpendicular to it,
// z = x cross y (so a mirrored matrix yields a proper rotation). A degenerate
// column is replaced by a perpendicular axis.
glm::dmat3 orthonormalAxes(const glm::dmat3& linear);

AxisFrame worldFrame();
AxisFrame meshLocalFrame(const glm::dmat4& meshTransform);
AxisFrame patientFrame(const Volume& volume);

// The world centre of a mesh's bounding box in its own frame (the default pivot).
glm::dvec3 meshCentre(const Mesh& mesh);

// Euler angles in degrees (about x, then y, then z, fixed axes) of a rotation,
// and back. y is kept in [-90, 90]; at +-90 (gimbal lock) x is 0.
glm::dvec3 eulerDegreesFromRotation(const glm::dmat3& rotation);
glm::dmat3 rotationFromEulerDegrees(const glm::dvec3& degrees);

struct Pose {
    glm::dvec3 positionMm{0.0};
    glm::dvec3 rotationDegrees{0.0};
};

// The pose of a transform (world from mesh) in a frame.
Pose poseInFrame(const glm::dmat4& meshTransform, const AxisFrame& frame);
// The transform with its position and rotation set to `pose` in `frame`, the
// rest of it (scale, shear) kept.
glm::dmat4 transformWithPose(const glm::dmat4& meshTransform, const Pose& pose, const AxisFrame& frame);

}  // namespace dovetail
