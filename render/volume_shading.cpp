#include "render/volume_shading.h"

#include <algorithm>

namespace dovetail {

std::string shadingDeclarations(const std::vector<bool>& shaded) {
    if (std::find(shaded.begin(), shaded.end(), true) == shaded.end()) return "";
    return R"glsl(
// Gradient shading by the headlight (scene/volume_shading.h, render/volume_shading.h).
uniform sampler3D normals[VOLUME_COUNT];    // outward normal and weight per voxel, as bytes
uniform mat4 normalToEye[VOLUME_COUNT];     // local normal to eye space (inverse transpose; upper 3x3)
uniform vec4 shadingTerms[VOLUME_COUNT];    // ambient, diffuse, specular, shininess
uniform bool headlightOrthographic;

// One-sided Blinn-Phong with the light at the eye: the half vector is the
// direction toward the eye. The colour is clamped to 1, as the reference's.
// `stored`: the normal texture's sample; its bytes decode as (b - 128) / 127.
vec3 headlightShade(vec3 rgb, vec4 stored, mat3 toEye, vec4 terms, vec3 eyePoint) {
    vec3 normal = toEye * (stored.xyz * (255.0 / 127.0) - 128.0 / 127.0);
    vec3 towardEye = headlightOrthographic ? vec3(0.0, 0.0, 1.0) : -eyePoint;
    // n.l with both normalised by one inverse square root. No normal (N = 0):
    // facing 0, as the reference has it.
    float lengths = dot(normal, normal) * dot(towardEye, towardEye);
    float facing = lengths > 0.0 ? max(dot(normal, towardEye), 0.0) * inversesqrt(lengths) : 0.0;
    vec3 lit = rgb * (terms.x + terms.y * facing) + terms.z * pow(facing, terms.w);
    return min(mix(rgb, lit, stored.w), vec3(1.0));
}
)glsl";
}

std::string shadingFunction(int slot) {
    std::string v = std::to_string(slot);
    return "vec3 shade" + v + "(vec3 coordinate, vec3 rgb, vec3 eyePoint) {\n"
           "    return headlightShade(rgb, textureLod(normals[" + v + "], coordinate, 0.0), mat3(normalToEye[" + v +
           "]),\n                          shadingTerms[" + v + "], eyePoint);\n}\n";
}

void VolumeShadingUniforms::locate(const ShaderProgram& program, const std::vector<bool>& shaded, int normalUnit) {
    shaded_ = shaded;
    normalToEye_.clear();
    terms_.clear();
    for (size_t i = 0; i < shaded.size(); ++i) {
        std::string index = "[" + std::to_string(i) + "]";
        normalToEye_.push_back(program.location(("normalToEye" + index).c_str()));
        terms_.push_back(program.location(("shadingTerms" + index).c_str()));
        if (shaded[i]) {
            program.use();
            setUniform(program.location(("normals" + index).c_str()), normalUnit + static_cast<int>(i));
        }
    }
    headlightOrthographic_ = program.location("headlightOrthographic");
}

void VolumeShadingUniforms::setVolumes(const Scene& scene, const std::vector<size_t>& volumes) const {
    for (size_t i = 0; i < shaded_.size() && i < volumes.size(); ++i) {
        if (!shaded_[i]) continue;
        const VolumeShading& s = scene.volumes[volumes[i]].shading;
        gl::Uniform4f(terms_[i], float(s.ambient), float(s.diffuse), float(s.specular), float(s.shininess));
    }
}

void VolumeShadingUniforms::setFrame(const Scene& scene, const std::vector<size_t>& volumes,
                                     const FrameView& view) const {
    setUniform(headlightOrthographic_, view.orthographic ? 1 : 0);
    for (size_t i = 0; i < shaded_.size() && i < volumes.size(); ++i) {
        if (!shaded_[i]) continue;
        // The normals are in the volume's local axes: eye from local is the
        // view after the placement; normals go through its inverse transpose.
        glm::dmat3 eyeFromLocal(view.eyeFromWorld * scene.volumes[volumes[i]].transform);
        setUniform(normalToEye_[i], glm::mat4(glm::dmat4(glm::transpose(glm::inverse(eyeFromLocal)))));
    }
}

}  // namespace dovetail
