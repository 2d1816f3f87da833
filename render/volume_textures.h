#pragma once
// Every volume of the scene on the GPU: its voxels as one 32-bit float 3D
// texture (trilinear, clamped at the edge) and its transfer table as a 1D texture.
#include <vector>

#include <glm/glm.hpp>

#include "render/gl_functions.h"
#include "scene/volume.h"

namespace dovetail {

class VolumeTextures {
public:
    VolumeTextures() = default;
    ~VolumeTextures();
    VolumeTextures(const VolumeTextures&) = delete;
    VolumeTextures& operator=(const VolumeTextures&) = delete;

    void upload(const std::vector<Volume>& volumes);
    void uploadTransferFunctions(const std::vector<Volume>& volumes);
    // Binds volume i's voxels to unit 2i and its transfer table to unit 2i + 1.
    void bind() const;
    size_t count() const { return voxelTextures_.size(); }
    // scalar * x + y gives the transfer texture coordinate.
    glm::vec2 transferMapping(size_t i) const { return transferMappings_[i]; }
    // From continuous voxel index to 3D texture coordinate.
    glm::dmat4 textureFromIndex(size_t i) const { return textureFromIndex_[i]; }

private:
    void release();
    std::vector<GLuint> voxelTextures_;
    std::vector<GLuint> transferTextures_;
    std::vector<glm::vec2> transferMappings_;
    std::vector<glm::dmat4> textureFromIndex_;
};

}  // namespace dovetail
