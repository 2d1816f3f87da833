#pragma once
// A shaded volume's normals, one RGBA byte quadruple per voxel, the data
// that the GL path (a trilinear RGBA8 texture) and both CPU references
// (sampleShadingNormal) read: the same bytes, so the same model
// (scene/volume_shading.h).
//
//   g   central difference of the scalar at the voxel centre, one voxel each
//       way along each index axis (scalar per voxel; the edge voxel repeated
//       beyond the volume)
//   G   the same gradient in the volume's local mm axes (through the inverse
//       transpose of index-to-local): anisotropic voxels turn it
//   v   = -G / |G| * min(|g| / saturation, 1): the outward normal, weighted by
//       the gradient's strength up to `saturation`, so that a strong edge
//       outweighs the noise of the faint matter beside it when interpolated
//   w   = min(|g| / floor, 1): the shading's weight (gradientFloor)
//   rgb = 128 + round(127 v), a = round(255 w)
//
// 8-bit unsigned normalised because llvmpipe filters such textures on its
// fast path (docs/performance.md); 128 + 127 v keeps 0 exact (an unsigned
// byte's 0.5 is not), the decoded component is byte * 255/127 / 255 - 128/127.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace dovetail {

struct Volume;

// The gradient's strength above which a voxel's normal counts fully in the
// interpolation: this share of the voxels' scalar span, per voxel.
constexpr double kNormalSaturationShare = 1e-2;

struct ShadingNormals {
    glm::ivec3 dims{0};
    std::vector<uint8_t> rgba;  // x fastest, then y, then z, as the voxels
};

ShadingNormals shadingNormals(const Volume& volume);

// A stored normal component, decoded (linear in the byte, so the trilinear
// interpolation of decoded values is the decoding of the interpolated byte).
constexpr double decodeNormalComponent(double byte) { return (byte - 128.0) / 127.0; }

// The trilinear sample of the decoded normals and weight at a continuous
// index, clamped to the outer voxel centres (as a texture clamped at the edge):
// xyz the (unnormalised) local normal, w the weight.
glm::dvec4 sampleShadingNormal(const ShadingNormals& normals, const glm::dvec3& index);

}  // namespace dovetail
