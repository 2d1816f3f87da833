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
#include "scene/scene.h"

namespace dovetail {

// Declarations shared by every shaded slot (after VOLUME_COUNT and the
// samplers and value maps): empty when no slot is shaded.
std::string shadingDeclarations(const std::vector<bool>& shaded);
// vec3 shade<slot>(vec3 coordinate, vec3 rgb, vec3 eyePoint): the shaded
// emission of slot's volume at a texture coordinate, seen from the eye at
// the origin (eyePoint: the same point in eye space, which the slice and
// polygon shaders hold already).
std::string shadingFunction(int slot);

class VolumeShadingUniforms {
public:
    // `shaded`: whether each slot's code shades; `normalUnit`: the texture
    // unit of slot 0's normal texture (gradient_textures.h).
    void locate(const ShaderProgram& program, const std::vector<bool>& shaded, int normalUnit);
    // Each shaded slot's terms (after its shading changed). The program must be in use.
    void setVolumes(const Scene& scene, const std::vector<size_t>& volumes) const;
    // Each frame: the normals' way into eye space and the headlight's kind.
    void setFrame(const Scene& scene, const std::vector<size_t>& volumes, const FrameView& view) const;

private:
    std::vector<bool> shaded_;
    std::vector<GLint> normalToEye_, terms_;
    GLint headlightOrthographic_ = -1;
};

}  // namespace dovetail
