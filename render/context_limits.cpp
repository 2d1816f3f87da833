#include "render/context_limits.h"

#include <algorithm>

#include "render/gl_functions.h"

namespace dovetail {

ContextLimits queryContextLimits() {
    auto integer = [](GLenum name) {
        GLint values[2] = {0, 0};  // GL_MAX_VIEWPORT_DIMS gives two
        gl::GetIntegerv(name, values);
        return name == GL_MAX_VIEWPORT_DIMS ? std::min(values[0], values[1]) : values[0];
    };
    ContextLimits limits;
    limits.renderer = reinterpret_cast<const char*>(gl::GetString(GL_RENDERER));
    limits.maxSamples = std::max(1, std::min({integer(GL_MAX_SAMPLES), integer(GL_MAX_COLOR_TEXTURE_SAMPLES),
                                              integer(GL_MAX_DEPTH_TEXTURE_SAMPLES)}));
    limits.maxImageSide =
        std::min({integer(GL_MAX_RENDERBUFFER_SIZE), integer(GL_MAX_VIEWPORT_DIMS), integer(GL_MAX_TEXTURE_SIZE)});
    return limits;
}

std::string contextRefuses(const RenderSettings& settings, const ContextLimits& limits) {
    if (settings.msaa > limits.maxSamples)
        return "msaa " + std::to_string(settings.msaa) + ": the GL context (" + limits.renderer + ") gives at most " +
               std::to_string(limits.maxSamples) + " samples per pixel";
    if (std::max(settings.width, settings.height) > limits.maxImageSide)
        return std::to_string(settings.width) + " x " + std::to_string(settings.height) + " pixels: the GL context (" +
               limits.renderer + ") draws at most " + std::to_string(limits.maxImageSide) + " pixels a side";
    return "";
}

std::vector<std::string> clampToContext(RenderSettings& settings, const ContextLimits& limits) {
    std::vector<std::string> lowered;
    if (settings.msaa > limits.maxSamples) {
        lowered.push_back("render.msaa " + std::to_string(settings.msaa) + ": the GL context (" + limits.renderer +
                          ") gives at most " + std::to_string(limits.maxSamples) + " samples per pixel; drawn with " +
                          std::to_string(limits.maxSamples));
        settings.msaa = limits.maxSamples;
    }
    for (auto [side, name] : {std::pair{&settings.width, "render.width"}, std::pair{&settings.height, "render.height"}})
        if (*side > limits.maxImageSide) {
            lowered.push_back(std::string(name) + " " + std::to_string(*side) + ": the GL context (" + limits.renderer +
                              ") draws at most " + std::to_string(limits.maxImageSide) + " pixels a side; drawn with " +
                              std::to_string(limits.maxImageSide));
            *side = limits.maxImageSide;
        }
    return lowered;
}

}  // namespace dovetail
