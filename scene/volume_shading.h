#pragma once
// Gradient shading of a volume's emission by the headlight (the camera's
// light, as the polygons are lit), one model for the GL path
// (render/volume_shading.h) and both CPU references:
//
//   gradient g: central differences of the scalar one voxel apart along each
//               index axis (scalar per voxel), trilinear samples clamped at the edge
//   normal n  = -G / |G|, G the gradient in world (or eye) coordinates:
//               dense matter inside a surface faces outward, toward a viewer outside
//   light l   = the direction toward the eye (so the half vector is l too)
//   lit       = rgb * (ambient + diffuse * max(n.l, 0)) + specular * max(n.l, 0)^shininess
//               one-sided: matter whose gradient faces away from the eye gets ambient only
//   emission  = min(mix(rgb, lit, w), 1), w = min(|g| / floor, 1): where the
//               scalar hardly changes (|g| below floor, gradientFloor) the
//               normal is noise, so the shading fades to the unshaded emission.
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

// |g| (scalar per voxel) below which the shading fades out: a thousandth of
// the span of the transfer function's points (1 when it has fewer than two).
double gradientFloor(const Volume& volume);

// The central-difference gradient at a continuous index (scalar per voxel,
// along the index axes), each sample clamped to the volume's bounds.
glm::dvec3 indexGradient(const Volume& volume, const glm::dvec3& index);

// The shaded colour of `rgb` for a gradient `indexGradientValue` (index axes)
// whose world direction is `worldGradient` (the same gradient through the
// inverse transpose of index-to-world), seen along `towardEye` (unit).
glm::dvec3 shadeEmission(const VolumeShading& shading, const glm::dvec3& rgb, double gradientMagnitude,
                         double floor, const glm::dvec3& worldGradient, const glm::dvec3& towardEye);

}  // namespace dovetail
