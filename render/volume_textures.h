#pragma once
// Every volume of the scene on the GPU: its voxels as one 16-bit normalised 3D
// texture (trilinear, clamped at the edge), and its transfer function as the
// uniforms that let the slice shader evaluate it exactly (piecewise linear).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/gl_functions.h"
#include "scene/volume.h"

namespace dovetail {

// A transfer function as a telescoping sum, branch-free on the GPU:
//   rgba(s) = delta[0] + sum_j delta[j] * clamp((s - start[j]) * inverseWidth[j], 0, 1)
// with delta[j] the change of rgba over segment j.
struct TransferUniforms {
    int pointCount = 0;
    std::vector<glm::vec2> segments;  // start scalar, 1 / segment width
    std::vector<glm::vec4> deltas;
    float unitDistance = 1.0f;
};

TransferUniforms transferUniforms(const TransferFunction& function);

class VolumeTextures {
public:
    VolumeTextures() = default;
    ~VolumeTextures();
    VolumeTextures(const VolumeTextures&) = delete;
    VolumeTextures& operator=(const VolumeTextures&) = delete;

    void upload(const std::vector<Volume>& volumes);
    // Binds volume i's voxels to texture unit i.
    void bind() const;
    // Binds only these volumes' (each to its unit) and unbinds the others'.
    void bind(const std::vector<size_t>& volumes) const;
    size_t count() const { return textures_.size(); }
    // scalar = texture value * x + y.
    glm::vec2 valueToScalar(size_t i) const { return valueToScalar_[i]; }
    // From continuous voxel index to 3D texture coordinate.
    glm::dmat4 textureFromIndex(size_t i) const { return textureFromIndex_[i]; }

private:
    void release();
    std::vector<GLuint> textures_;
    std::vector<glm::vec2> valueToScalar_;
    std::vector<glm::dmat4> textureFromIndex_;
    std::vector<uint16_t> quantized_;
};

}  // namespace dovetail
