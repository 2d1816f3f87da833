#include "render/gradient_textures.h"

#include "scene/shading_normals.h"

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
    for (size_t i = 0; i < volumes.size(); ++i) {
        if (i >= shaded.size() || !shaded[i]) continue;
        const ShadingNormals normals = shadingNormals(scene.volumes[volumes[i]]);
        const glm::ivec3 n = normals.dims;
        gl::GenTextures(1, &textures_[i]);
        gl::BindTexture(GL_TEXTURE_3D, textures_[i]);
        gl::PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        gl::TexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, n.x, n.y, n.z, 0, GL_RGBA, GL_UNSIGNED_BYTE, normals.rgba.data());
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
