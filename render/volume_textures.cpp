#include "render/volume_textures.h"

#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

namespace dovetail {

VolumeTextures::~VolumeTextures() { release(); }

void VolumeTextures::release() {
    if (!voxelTextures_.empty()) gl::DeleteTextures(static_cast<GLsizei>(voxelTextures_.size()), voxelTextures_.data());
    if (!transferTextures_.empty())
        gl::DeleteTextures(static_cast<GLsizei>(transferTextures_.size()), transferTextures_.data());
    voxelTextures_.clear();
    transferTextures_.clear();
}

void VolumeTextures::upload(const std::vector<Volume>& volumes) {
    release();
    GLint maxSize = 0;
    gl::GetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
    voxelTextures_.resize(volumes.size());
    transferTextures_.resize(volumes.size());
    textureFromIndex_.resize(volumes.size());
    gl::GenTextures(static_cast<GLsizei>(volumes.size()), voxelTextures_.data());
    gl::GenTextures(static_cast<GLsizei>(volumes.size()), transferTextures_.data());
    gl::PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (size_t i = 0; i < volumes.size(); ++i) {
        const Volume& v = volumes[i];
        if (v.dims.x > maxSize || v.dims.y > maxSize || v.dims.z > maxSize)
            throw std::runtime_error("volume '" + v.name + "' exceeds the largest 3D texture (" +
                                     std::to_string(maxSize) + " voxels a side)");
        gl::BindTexture(GL_TEXTURE_3D, voxelTextures_[i]);
        gl::TexImage3D(GL_TEXTURE_3D, 0, GL_R32F, v.dims.x, v.dims.y, v.dims.z, 0, GL_RED, GL_FLOAT,
                       v.voxels.data());
        gl::TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl::TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
            gl::TexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
        // Voxel centre i sits at texture coordinate (i + 0.5) / n.
        glm::dvec3 dims(v.dims);
        textureFromIndex_[i] = glm::translate(glm::scale(glm::dmat4(1.0), 1.0 / dims), glm::dvec3(0.5));
    }
    uploadTransferFunctions(volumes);
}

void VolumeTextures::uploadTransferFunctions(const std::vector<Volume>& volumes) {
    transferMappings_.resize(volumes.size());
    for (size_t i = 0; i < volumes.size(); ++i) {
        TransferTable table = buildTransferTable(volumes[i].transfer);
        gl::BindTexture(GL_TEXTURE_1D, transferTextures_[i]);
        gl::TexImage1D(GL_TEXTURE_1D, 0, GL_RGBA32F, TransferTable::kSize, 0, GL_RGBA, GL_FLOAT,
                       table.entries.data());
        gl::TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl::TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl::TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        // Matches TransferTable::textureCoordinate: entry j at (j + 0.5) / size.
        double n = TransferTable::kSize;
        double scale = (n - 1) / (n * (table.scalarMax - table.scalarMin));
        double offset = (0.5 - table.scalarMin * (n - 1) / (table.scalarMax - table.scalarMin)) / n;
        transferMappings_[i] = glm::vec2(scale, offset);
    }
}

void VolumeTextures::bind() const {
    for (size_t i = 0; i < voxelTextures_.size(); ++i) {
        gl::ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(2 * i));
        gl::BindTexture(GL_TEXTURE_3D, voxelTextures_[i]);
        gl::ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(2 * i + 1));
        gl::BindTexture(GL_TEXTURE_1D, transferTextures_[i]);
    }
    gl::ActiveTexture(GL_TEXTURE0);
}

}  // namespace dovetail
