#include "render/volume_shading.h"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

namespace dovetail {

std::string shadingDeclarations(const std::vector<bool>& shaded) {
    if (std::find(shaded.begin(), shaded.end(), true) == shaded.end()) return "";
    return R"glsl(
// Gradient shading by the headlight (scene/volume_shading.h, render/volume_shading.h).
uniform mat4 eyeFromTexture[VOLUME_COUNT];
uniform mat4 gradientToEye[VOLUME_COUNT];   // index-axis gradient to eye space (inverse transpose)
uniform vec3 texelSize[VOLUME_COUNT];       // one voxel in texture coordinates
uniform vec4 shadingTerms[VOLUME_COUNT];    // ambient, diffuse, specular, shininess
uniform float gradientFloor[VOLUME_COUNT];  // |gradient| per voxel below which shading fades out
uniform bool headlightOrthographic;
)glsl" + std::string(kGradientFromTexture ? "uniform sampler3D gradients[VOLUME_COUNT];  // index-axis gradient per voxel\n" : "") + R"glsl(

// One-sided Blinn-Phong with the light at the eye: the half vector is the
// direction toward the eye. The colour is clamped to 1, as the reference's.
vec3 headlightShade(vec3 rgb, vec3 gradient, vec3 eyeGradient, vec4 terms, float floorMagnitude, vec3 eyePoint) {
    float magnitude = length(gradient);
    float eyeLength = length(eyeGradient);
    if (magnitude <= 0.0 || eyeLength <= 0.0) return rgb;
    vec3 normal = -eyeGradient / eyeLength;
    vec3 towardEye = headlightOrthographic ? vec3(0.0, 0.0, 1.0) : normalize(-eyePoint);
    float facing = max(dot(normal, towardEye), 0.0);
    vec3 lit = rgb * (terms.x + terms.y * facing) + terms.z * pow(facing, terms.w);
    return min(mix(rgb, lit, min(magnitude / floorMagnitude, 1.0)), vec3(1.0));
}
)glsl";
}

std::string shadingFunction(int slot) {
    std::string v = std::to_string(slot);
    std::string sample = "textureLod(voxels[" + v + "], coordinate ";
    auto difference = [&](const char* axis) {
        std::string step = std::string("vec3(") + (axis[0] == 'x' ? "h.x, 0.0, 0.0" : axis[0] == 'y' ? "0.0, h.y, 0.0" : "0.0, 0.0, h.z") + ")";
        return sample + "+ " + step + ", 0.0).r - " + sample + "- " + step + ", 0.0).r";
    };
    std::string gradient =
        kGradientFromTexture
            ? "    vec3 gradient = textureLod(gradients[" + v + "], coordinate, 0.0).xyz;\n"
            : "    vec3 h = texelSize[" + v + "];\n"
              "    vec3 gradient = 0.5 * valueToScalar[" + v + "].x * vec3(" + difference("x") + ",\n"
              "        " + difference("y") + ",\n        " + difference("z") + ");\n";
    return "vec3 shade" + v + "(vec3 coordinate, vec3 rgb) {\n" + gradient +
           "    vec3 eyePoint = (eyeFromTexture[" + v + "] * vec4(coordinate, 1.0)).xyz;\n"
           "    return headlightShade(rgb, gradient, (gradientToEye[" + v + "] * vec4(gradient, 0.0)).xyz,\n"
           "                          shadingTerms[" + v + "], gradientFloor[" + v + "], eyePoint);\n}\n";
}

void VolumeShadingUniforms::locate(const ShaderProgram& program, const std::vector<bool>& shaded, int gradientUnit) {
    shaded_ = shaded;
    eyeFromTexture_.clear();
    gradientToEye_.clear();
    texelSize_.clear();
    terms_.clear();
    floor_.clear();
    for (size_t i = 0; i < shaded.size(); ++i) {
        std::string index = "[" + std::to_string(i) + "]";
        eyeFromTexture_.push_back(program.location(("eyeFromTexture" + index).c_str()));
        gradientToEye_.push_back(program.location(("gradientToEye" + index).c_str()));
        texelSize_.push_back(program.location(("texelSize" + index).c_str()));
        terms_.push_back(program.location(("shadingTerms" + index).c_str()));
        floor_.push_back(program.location(("gradientFloor" + index).c_str()));
        if (kGradientFromTexture && shaded[i]) {
            program.use();
            setUniform(program.location(("gradients" + index).c_str()), gradientUnit + static_cast<int>(i));
        }
    }
    headlightOrthographic_ = program.location("headlightOrthographic");
}

void VolumeShadingUniforms::setVolumes(const Scene& scene, const std::vector<size_t>& volumes) const {
    for (size_t i = 0; i < shaded_.size() && i < volumes.size(); ++i) {
        if (!shaded_[i]) continue;
        const Volume& volume = scene.volumes[volumes[i]];
        const VolumeShading& s = volume.shading;
        gl::Uniform4f(terms_[i], float(s.ambient), float(s.diffuse), float(s.specular), float(s.shininess));
        setUniform(floor_[i], static_cast<float>(gradientFloor(volume)));
        glm::vec3 texel = 1.0f / glm::vec3(volume.dims);
        gl::Uniform3f(texelSize_[i], texel.x, texel.y, texel.z);
    }
}

void VolumeShadingUniforms::setFrame(const Scene& scene, const std::vector<size_t>& volumes, const FrameView& view,
                                     const std::vector<glm::mat4>& textureFromEye) const {
    setUniform(headlightOrthographic_, view.orthographic ? 1 : 0);
    glm::dmat4 worldFromEye = glm::inverse(view.eyeFromWorld);
    for (size_t i = 0; i < shaded_.size() && i < volumes.size(); ++i) {
        if (!shaded_[i]) continue;
        setUniform(eyeFromTexture_[i], glm::inverse(textureFromEye[i]));
        // d scalar / d eye = (d index / d eye)^T d scalar / d index.
        glm::dmat3 indexFromEye(glm::inverse(scene.volumes[volumes[i]].indexToWorld()) * worldFromEye);
        setUniform(gradientToEye_[i], glm::mat4(glm::dmat4(glm::transpose(indexFromEye))));
    }
}

}  // namespace dovetail
