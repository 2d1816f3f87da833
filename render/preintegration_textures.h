#pragma once
// Each volume's pre-integration table (preintegration_table.h) as an RGBA32F
// 2D texture, bilinear, clamped at the edge: built on the CPU from the
// volume's transfer function over its value range, again only when a transfer
// function changes (the table does not depend on the slices).
#include <vector>

#include <glm/glm.hpp>

#include "render/gl_functions.h"
#include "render/volume_textures.h"
#include "scene/scene.h"

namespace dovetail {

class PreintegrationTextures {
public:
    PreintegrationTextures() = default;
    ~PreintegrationTextures();
    PreintegrationTextures(const PreintegrationTextures&) = delete;
    PreintegrationTextures& operator=(const PreintegrationTextures&) = delete;

    // One table per slot: slot i's of scene volume volumes[i].
    void upload(const Scene& scene, const std::vector<size_t>& volumes, const VolumeTextures& textures);
    void release();
    // Binds slot i's table to texture unit firstUnit + i.
    void bind(int firstUnit) const;
    size_t count() const { return textures_.size(); }
    // From the volume texture's value to the table's texture coordinate.
    glm::vec2 tableFromValue(size_t i) const { return tableFromValue_[i]; }

private:
    std::vector<GLuint> textures_;
    std::vector<glm::vec2> tableFromValue_;
};

}  // namespace dovetail
