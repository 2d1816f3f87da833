#pragma once
// Each shaded volume's normals on the GPU (scene/shading_normals.h): the
// very bytes the CPU references interpolate, as an RGBA8 3D texture read
// with the trilinear filter, clamped at the edge like the voxels. One fetch
// a sample, on llvmpipe's fast path for 8-bit unsigned normalised formats.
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
