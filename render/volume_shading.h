#pragma once
// The GL side of gradient shading (the model: scene/volume_shading.h): the
// shader code a shaded volume's accumulate<i> calls (slice_shader.h), and the
// uniforms it reads. Generated only for the volumes whose shading is on, so a
// scene without shading builds the very programs it built before.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/frame_view.h"
#include "render/shader_program.h"
#include "render/volume_textures.h"
#include "scene/scene.h"

namespace dovetail {

// Where the gradient comes from: six reads of the voxels (central differences
// one texel apart) or one read of a precomputed gradient texture
// (gradient_textures.h), the same model either way. docs/performance.md
// has what llvmpipe makes of each.
constexpr bool kGradientFromTexture = true;

// Declarations shared by every shaded slot (after VOLUME_COUNT and the
// samplers and value maps): empty when no slot is shaded.
std::string shadingDeclarations(const std::vector<bool>& shaded);
// vec3 shade<slot>(vec3 coordinate, vec3 rgb): the shaded emission of slot's
// volume at a texture coordinate, central differences one texel apart.
std::string shadingFunction(int slot);

class VolumeShadingUniforms {
public:
    // `shaded`: whether each slot's code shades; `gradientUnit`: the texture
    // unit of slot 0's gradient texture (kGradientFromTexture).
    void locate(const ShaderProgram& program, const std::vector<bool>& shaded, int gradientUnit);
    // Each shaded slot's terms, gradient floor and texel size (after its
    // shading or transfer function changed). The program must be in use.
    void setVolumes(const Scene& scene, const std::vector<size_t>& volumes) const;
    // Each frame: the gradients' way into eye space and the headlight's
    // direction. `textureFromEye`: each slot's, as the sampling sets it.
    void setFrame(const Scene& scene, const std::vector<size_t>& volumes, const FrameView& view,
                  const std::vector<glm::mat4>& textureFromEye) const;

private:
    std::vector<bool> shaded_;
    std::vector<GLint> eyeFromTexture_, gradientToEye_, texelSize_, terms_, floor_;
    GLint headlightOrthographic_ = -1;
};

}  // namespace dovetail
