#pragma once
// Volumes and meshes with closed-form distances, for the planning tests.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/procedural.h"
#include "scene/volume.h"

namespace dovetail {

inline glm::dvec3 apply(const glm::dmat4& m, const glm::dvec3& p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); }

inline Volume floatVolume(const glm::ivec3& dims, const glm::dvec3& spacing) {
    Volume volume;
    volume.id = 1;
    volume.name = "structure";
    volume.dims = dims;
    volume.voxels.allocate(ScalarType::Float32, static_cast<size_t>(dims.x) * dims.y * dims.z);
    volume.indexToLocal = indexToLocalFromSpacing(spacing);
    return volume;
}

inline Mesh sphereMesh(double radius, const glm::dmat4& transform, int segments = 32, int rings = 16) {
    Mesh mesh;
    mesh.id = 2;
    mesh.name = "sphere";
    generateMesh({.shape = MeshShape::Sphere, .radius = radius, .segments = segments, .rings = rings}, mesh);
    mesh.transform = transform;
    return mesh;
}

// A binary box of voxels [low, high] (indices, inclusive) at value 1.
inline Volume boxVolume(const glm::ivec3& dims, const glm::dvec3& spacing, const glm::ivec3& low, const glm::ivec3& high) {
    Volume volume = floatVolume(dims, spacing);
    size_t i = 0;
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x, ++i) {
                glm::ivec3 v(x, y, z);
                bool inside = glm::all(glm::greaterThanEqual(v, low)) && glm::all(glm::lessThanEqual(v, high));
                volume.voxels.set(i, inside ? 1.0f : 0.0f);
            }
    return volume;
}

// A straight tube along the volume's z axis through index (axisX, axisY), of
// radius `radius` mm, its voxels the partial-volume ramp 0.5 + (R - r) / w
// clamped to [0, 1] with w = 4 voxels, so the 0.5 surface is the cylinder
// up to trilinear interpolation (see tubeSurfaceBound) and cells crossing it
// hold no clamped corner (they lie within sqrt(3) < 2 voxels of it).
inline Volume tubeVolume(const glm::ivec3& dims, double spacing, glm::dvec2 axis, double radius) {
    Volume volume = floatVolume(dims, glm::dvec3(spacing));
    size_t i = 0;
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x, ++i) {
                double r = glm::length((glm::dvec2(x, y) - axis) * spacing);
                volume.voxels.set(i, static_cast<float>(glm::clamp(0.5 + (radius - r) / (4.0 * spacing), 0.0, 1.0)));
            }
    return volume;
}

// Trilinear interpolation of f misses f by at most sum_a s_a^2 / 8 * max|f_aa|
// (linear interpolation's error, per axis of the tensor product). For r, the
// distance to the axis, f_xx and f_yy are at most 1 / r and f_zz is 0, so the
// interpolated ramp crosses 0.5 within s^2 / (4 r) of the cylinder, with r at
// least R - 2 s in the cells that cross it.
inline double tubeSurfaceBound(double spacing, double radius) { return spacing * spacing / (4.0 * (radius - 2.0 * spacing)); }


}  // namespace dovetail
