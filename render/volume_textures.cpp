#include "render/volume_textures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

namespace dovetail {

TransferUniforms transferUniforms(const TransferFunction& function) {
    TransferUniforms u;
    u.unitDistance = static_cast<float>(function.unitDistance);
    u.pointCount = static_cast<int>(function.points.size());
    for (int j = 0; j < u.pointCount; ++j) {
        const TransferPoint& p = function.points[j];
        if (j == 0) {
            u.segments.emplace_back(0.0f, 0.0f);
            u.deltas.emplace_back(p.rgba);
            continue;
        }
        const TransferPoint& previous = function.points[j - 1];
        u.segments.emplace_back(previous.scalar, 1.0 / (p.scalar - previous.scalar));
        u.deltas.emplace_back(p.rgba - previous.rgba);
    }
    return u;
}

VolumeTextures::~VolumeTextures() { release(); }

void VolumeTextures::release() {
    if (!textures_.empty()) gl::DeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
    textures_.clear();
}

void VolumeTextures::upload(const std::vector<Volume>& volumes) {
    release();
    GLint maxSize = 0;
    gl::GetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
    textures_.resize(volumes.size());
    textureFromIndex_.resize(volumes.size());
    valueToScalar_.resize(volumes.size());
    gl::GenTextures(static_cast<GLsizei>(volumes.size()), textures_.data());
    gl::PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (size_t i = 0; i < volumes.size(); ++i) {
        const Volume& v = volumes[i];
        if (v.dims.x > maxSize || v.dims.y > maxSize || v.dims.z > maxSize)
            throw std::runtime_error("volume '" + v.name + "' exceeds the largest 3D texture (" +
                                     std::to_string(maxSize) + " voxels a side)");
        // 16 bits normalised over the volume's own range: half the memory of
        // float and faster to filter on llvmpipe; the scalar is off by at most
        // range / 131070 (docs/design.md).
        glm::dvec2 range = v.scalarRange();
        double width = range.y - range.x;
        // Integer volumes spanning at most 65536 values map exactly.
        double scale = width > 65535.0 || v.voxels.type() == ScalarType::Float32 ||
                               v.voxels.type() == ScalarType::Float64
                           ? 65535.0 / width
                           : 1.0;
        if (width > 0 && scale == 1.0) width = 65535.0;
        valueToScalar_[i] = glm::vec2(width, range.x);
        quantized_.resize(v.voxels.count());
        for (size_t j = 0; j < quantized_.size(); ++j)
            quantized_[j] = width > 0 ? static_cast<uint16_t>(std::lround((v.voxels.at(j) - range.x) * scale)) : 0;
        gl::BindTexture(GL_TEXTURE_3D, textures_[i]);
        gl::TexImage3D(GL_TEXTURE_3D, 0, GL_R16, v.dims.x, v.dims.y, v.dims.z, 0, GL_RED, GL_UNSIGNED_SHORT,
                       quantized_.data());
        gl::TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl::TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
            gl::TexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
        // Voxel centre i sits at texture coordinate (i + 0.5) / n.
        glm::dvec3 dims(v.dims);
        textureFromIndex_[i] = glm::translate(glm::scale(glm::dmat4(1.0), 1.0 / dims), glm::dvec3(0.5));
    }
    quantized_.clear();
    quantized_.shrink_to_fit();
}

void VolumeTextures::bind() const {
    for (size_t i = 0; i < textures_.size(); ++i) {
        gl::ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(i));
        gl::BindTexture(GL_TEXTURE_3D, textures_[i]);
    }
    gl::ActiveTexture(GL_TEXTURE0);
}

void VolumeTextures::bind(const std::vector<size_t>& volumes) const {
    for (size_t i = 0; i < textures_.size(); ++i) {
        gl::ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(i));
        bool used = std::find(volumes.begin(), volumes.end(), i) != volumes.end();
        gl::BindTexture(GL_TEXTURE_3D, used ? textures_[i] : 0);
    }
    gl::ActiveTexture(GL_TEXTURE0);
}

}  // namespace dovetail
