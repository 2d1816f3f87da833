#include "render/gradient_textures.h"

#include <algorithm>

namespace dovetail {

void GradientTextures::release() {
    for (GLuint texture : textures_)
        if (texture) gl::DeleteTextures(1, &texture);
    textures_.clear();
    uploaded_ = false;
}

void GradientTextures::upload(const Scene& scene, const std::vector<size_t>& volumes, const std::vector<bool>& shaded) {
    release();
    textures_.assign(volumes.size(), 0);
    std::vector<float> gradients;
    for (size_t i = 0; i < volumes.size(); ++i) {
        if (i >= shaded.size() || !shaded[i]) continue;
        const Volume& volume = scene.volumes[volumes[i]];
        const glm::ivec3 n = volume.dims;
        auto at = [&](int x, int y, int z) {
            return volume.voxel(std::clamp(x, 0, n.x - 1), std::clamp(y, 0, n.y - 1), std::clamp(z, 0, n.z - 1));
        };
        gradients.resize(size_t(3) * n.x * n.y * n.z);
        size_t k = 0;
        for (int z = 0; z < n.z; ++z)
            for (int y = 0; y < n.y; ++y)
                for (int x = 0; x < n.x; ++x) {
                    gradients[k++] = static_cast<float>(0.5 * (at(x + 1, y, z) - at(x - 1, y, z)));
                    gradients[k++] = static_cast<float>(0.5 * (at(x, y + 1, z) - at(x, y - 1, z)));
                    gradients[k++] = static_cast<float>(0.5 * (at(x, y, z + 1) - at(x, y, z - 1)));
                }
        gl::GenTextures(1, &textures_[i]);
        gl::BindTexture(GL_TEXTURE_3D, textures_[i]);
        gl::PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        gl::TexImage3D(GL_TEXTURE_3D, 0, GL_RGB16F, n.x, n.y, n.z, 0, GL_RGB, GL_FLOAT, gradients.data());
        gl::TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl::TexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
            gl::TexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
    }
    gl::BindTexture(GL_TEXTURE_3D, 0);
    uploaded_ = true;
}

void GradientTextures::bind(int firstUnit) const {
    for (size_t i = 0; i < textures_.size(); ++i) {
        if (!textures_[i]) continue;
        gl::ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(firstUnit + i));
        gl::BindTexture(GL_TEXTURE_3D, textures_[i]);
    }
    gl::ActiveTexture(GL_TEXTURE0);
}

}  // namespace dovetail
