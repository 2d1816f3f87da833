#pragma once
// Gradient shading of a volume's emission by the headlight (the camera's
// light, as the polygons are lit), one model for the GL path
// (render/volume_shading.h) and both CPU references:
//
//   per voxel   the outward normal v and weight w of scene/shading_normals.h,
//               stored as bytes (central differences, in the local mm axes)
//   at a point  N, W: the trilinear samples of v and w (voxel centres,
//               clamped at the edge), the same bytes on the CPU and the GPU
//   normal n  = M N / |M N|, M the inverse transpose of the placement
//               (local to world or eye); 0 where N = 0
//   light l   = the direction toward the eye (so the half vector is l too)
//   lit       = rgb * (ambient + diffuse * max(n.l, 0)) + specular * max(n.l, 0)^shininess
//               one-sided: matter whose normal faces away from the eye gets ambient only
//   emission  = min(mix(rgb, lit, W), 1): where the scalar hardly changes
//               (|g| below gradientFloor) the normal is noise, so the
//               shading fades to the unshaded emission.
// Only the emitted colour is shaded; opacity and extinction are unchanged.
#include <glm/glm.hpp>

namespace dovetail {

struct Volume;

struct VolumeShading {
    bool enabled = false;  // off: the volume is drawn unshaded, as before shading existed
    double ambient = 0.3, diffuse = 0.6, specular = 0.3;
    double shininess = 20.0;  // at least 1
    bool operator==(const VolumeShading&) const = default;
};

// |g| (scalar per voxel) below which the shading fades out: this share of the
// span of the voxels' scalars (1 when they are all equal). Of the data, not
// of the transfer function, so that editing one leaves the normals as stored.
constexpr double kGradientFloorShare = 1e-3;
double gradientFloor(const Volume& volume);

// The shaded colour of `rgb` at weight `weight` (W) for a normal
// `worldNormal` (M N: any length, 0 for none), seen along `towardEye` (unit).
glm::dvec3 shadeEmission(const VolumeShading& shading, const glm::dvec3& rgb, double weight,
                         const glm::dvec3& worldNormal, const glm::dvec3& towardEye);

}  // namespace dovetail
