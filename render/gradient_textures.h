#pragma once
// Each shaded volume's gradient on the GPU, precomputed: the central
// difference at every voxel centre (scalar per voxel along the index axes,
// the edge voxels repeated beyond the volume, as the voxel texture clamps),
// an RGB16F 3D texture read with the same trilinear filter. Interpolating
// the voxel centres' differences is exactly the central difference of the
// interpolated scalar one voxel apart (the filter's weights are the same at
// p and p +- 1 voxel), so this is the model of scene/volume_shading.h read
// with one texture fetch instead of six.
#include <vector>

#include "render/gl_functions.h"
#include "scene/scene.h"

namespace dovetail {

class GradientTextures {
public:
    GradientTextures() = default;
    ~GradientTextures() { release(); }
    GradientTextures(const GradientTextures&) = delete;
    GradientTextures& operator=(const GradientTextures&) = delete;

    // Slot i's texture when shaded[i] (volumes[i] is its scene volume).
    void upload(const Scene& scene, const std::vector<size_t>& volumes, const std::vector<bool>& shaded);
    bool uploaded() const { return uploaded_; }
    // Slot i's texture on unit firstUnit + i (the shaded slots only).
    void bind(int firstUnit) const;
    void release();

private:
    std::vector<GLuint> textures_;  // 0 for unshaded slots
    bool uploaded_ = false;
};

}  // namespace dovetail
