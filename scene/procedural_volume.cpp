#include <algorithm>
#include <cmath>

#include "scene/procedural.h"

namespace dovetail {
namespace {

uint64_t splitMix64(uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

// A deterministic value in [0, 1) for one lattice point.
double latticeValue(uint64_t seed, int x, int y, int z) {
    uint64_t h = splitMix64(seed);
    h = splitMix64(h ^ static_cast<uint32_t>(x));
    h = splitMix64(h ^ static_cast<uint32_t>(y));
    h = splitMix64(h ^ static_cast<uint32_t>(z));
    return (h >> 11) * (1.0 / 9007199254740992.0);
}

double smoothNoise(uint64_t seed, const glm::dvec3& p) {
    glm::dvec3 cell = glm::floor(p);
    glm::dvec3 t = p - cell;
    t = t * t * (3.0 - 2.0 * t);  // smoothstep keeps the field C1 across cells
    int x = static_cast<int>(cell.x), y = static_cast<int>(cell.y), z = static_cast<int>(cell.z);
    double result = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        int dx = corner & 1, dy = (corner >> 1) & 1, dz = (corner >> 2) & 1;
        double weight = (dx ? t.x : 1 - t.x) * (dy ? t.y : 1 - t.y) * (dz ? t.z : 1 - t.z);
        result += weight * latticeValue(seed, x + dx, y + dy, z + dz);
    }
    return result;
}

}  // namespace

void generateVolume(const ProceduralVolume& description, Volume& volume) {
    volume.dims = description.dims;
    volume.indexToLocal = indexToLocalFromSpacing(description.spacing);
    size_t count = static_cast<size_t>(volume.dims.x) * volume.dims.y * volume.dims.z;
    volume.voxels.allocate(ScalarType::Float32, count);

    glm::dvec3 extent = glm::dvec3(volume.dims) * description.spacing;
    glm::dvec3 centre = 0.5 * extent;
    double radius = description.radius.value_or(0.5 * std::min({extent.x, extent.y, extent.z}));
    double spacingMax = std::max({description.spacing.x, description.spacing.y, description.spacing.z});
    double thickness = description.thickness.value_or(2.0 * spacingMax);
    float value = static_cast<float>(description.value);

    size_t i = 0;
    for (int z = 0; z < volume.dims.z; ++z)
        for (int y = 0; y < volume.dims.y; ++y)
            for (int x = 0; x < volume.dims.x; ++x, ++i) {
                glm::dvec3 voxelCentre = (glm::dvec3(x, y, z) + 0.5) * description.spacing;
                double distance = glm::length(voxelCentre - centre);
                switch (description.shape) {
                    case VolumeShape::Box: volume.voxels.set(i, value); break;
                    case VolumeShape::Sphere:
                        volume.voxels.set(i, distance <= radius ? value : 0.0f);
                        break;
                    case VolumeShape::Shell:
                        volume.voxels.set(i, (distance <= radius && distance >= radius - thickness) ? value : 0.0f);
                        break;
                    case VolumeShape::Noise:
                        volume.voxels.set(i, static_cast<float>(
                            description.value *
                            smoothNoise(description.seed, glm::dvec3(x, y, z) / description.featureSize)));
                        break;
                }
            }
}

}  // namespace dovetail
