#pragma once
// What a generated volume or mesh is made from: the scene file's `procedural`
// objects (procedural.h generates them; a volume or mesh keeps its description
// as its source, source.h).
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

namespace dovetail {

enum class VolumeShape { Box, Sphere, Shell, Noise };

struct ProceduralVolume {
    VolumeShape shape = VolumeShape::Box;
    glm::ivec3 dims{16};
    glm::dvec3 spacing{1.0};
    double value = 1.0;
    uint64_t seed = 1;
    std::optional<double> radius;     // sphere and shell, mm; default half the smallest extent
    std::optional<double> thickness;  // shell, mm; default two of the largest spacing
    double featureSize = 8.0;         // noise, voxels between lattice points

    bool operator==(const ProceduralVolume&) const = default;
};

enum class MeshShape { Quad, Box, Sphere, Cylinder, Torus };

struct ProceduralMesh {
    MeshShape shape = MeshShape::Quad;
    glm::dvec3 size{10.0};  // quad: x, y; box: x, y, z
    double radius = 5.0;       // sphere, cylinder, torus (ring radius)
    double tubeRadius = 1.5;   // torus
    double height = 10.0;      // cylinder, along z
    int segments = 32;         // around the axis
    int rings = 16;            // sphere rings, torus tube segments

    bool operator==(const ProceduralMesh&) const = default;
};

}  // namespace dovetail
