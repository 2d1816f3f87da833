#include "render/preintegration_textures.h"

#include "render/preintegration_table.h"

namespace dovetail {

PreintegrationTextures::~PreintegrationTextures() { release(); }

void PreintegrationTextures::release() {
    if (!textures_.empty()) gl::DeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
    textures_.clear();
    tableFromValue_.clear();
}

void PreintegrationTextures::upload(const Scene& scene, const std::vector<size_t>& volumes,
                                    const VolumeTextures& textures) {
    release();
    for (size_t v : volumes) {
        const Volume& volume = scene.volumes[v];
        glm::dvec2 range = volume.scalarRange();
        PreintegrationTable table(volume.transfer, range.x, range.y);
        const int size = table.size();
        // Node k's texel centre at (k + 0.5) / size; scalar = value * a + b.
        glm::dvec2 valueToScalar(textures.valueToScalar(v));
        double perScalar = range.y > range.x ? (size - 1) / (range.y - range.x) : 0.0;
        tableFromValue_.push_back(glm::vec2(valueToScalar.x * perScalar / size,
                                            ((valueToScalar.y - range.x) * perScalar + 0.5) / size));
        GLuint texture = 0;
        gl::GenTextures(1, &texture);
        textures_.push_back(texture);
        gl::BindTexture(GL_TEXTURE_2D, texture);
        gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        gl::TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, size, size, 0, GL_RGBA, GL_FLOAT, table.entries().data());
    }
    gl::BindTexture(GL_TEXTURE_2D, 0);
}

void PreintegrationTextures::bind(int firstUnit) const {
    for (size_t i = 0; i < textures_.size(); ++i) {
        gl::ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(firstUnit + i));
        gl::BindTexture(GL_TEXTURE_2D, textures_[i]);
    }
    gl::ActiveTexture(GL_TEXTURE0);
}

}  // namespace dovetail
