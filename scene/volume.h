#pragma once
#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/object_id.h"
#include "scene/source.h"
#include "scene/transfer_function.h"
#include "scene/volume_shading.h"
#include "scene/voxel_data.h"

namespace dovetail {

// A scalar grid. Voxel centres sit at integer indices; the bounds reach half a
// voxel beyond them. Inside the bounds sampling is trilinear, clamped at the
// edge; outside them the volume is empty.
struct Volume {
    ObjectId id = kNoObjectId;
    std::string name;
    glm::ivec3 dims{0};
    VoxelData voxels;                    // native type, x fastest, then y, then z
    glm::dmat4 indexToLocal{1.0};        // from the file or from the spacing
    glm::dmat4 transform{1.0};           // the scene's placement
    TransferFunction transfer;
    bool visible = true;
    // Multiplies the extinction the transfer function gives (1: as it says;
    // 0: the volume lets all light through, as if hidden).
    double opacityScale = 1.0;
    // Gradient shading of the emission by the headlight (off by default).
    VolumeShading shading;
    VolumeSource source;
    // What the file said (empty or defaults for procedural volumes).
    std::string modality;
    double windowCenter = 0.0, windowWidth = 0.0;  // 0 width: none given

    bool operator==(const Volume&) const = default;

    glm::dmat4 indexToWorld() const { return transform * indexToLocal; }
    double voxel(int x, int y, int z) const {
        return voxels.at((static_cast<size_t>(z) * dims.y + y) * dims.x + x);
    }
    // Trilinear sample at a continuous index; `inside` is false beyond the bounds.
    double sampleIndex(const glm::dvec3& index, bool& inside) const;
    // The eight corners of the bounds in world space.
    std::array<glm::dvec3, 8> worldCorners() const;
    // Smallest and largest voxel value.
    glm::dvec2 scalarRange() const;
};

// Index-to-local for a grid of this spacing whose bounds start at the origin.
glm::dmat4 indexToLocalFromSpacing(const glm::dvec3& spacing);

}  // namespace dovetail
