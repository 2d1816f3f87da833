#pragma once
// What the current GL context can give, asked once it exists and before any
// volume is uploaded, so that settings it cannot render are refused up front
// (exit 2 with the reason) instead of failing after the scene is loaded.
#include <string>

#include "scene/render_settings.h"

namespace dovetail {

struct ContextLimits {
    std::string renderer;  // GL_RENDERER, for the message
    // The fewest of GL_MAX_SAMPLES (multisampled renderbuffers, the target),
    // GL_MAX_COLOR_TEXTURE_SAMPLES and GL_MAX_DEPTH_TEXTURE_SAMPLES.
    int maxSamples = 1;
    // The fewest of GL_MAX_RENDERBUFFER_SIZE, GL_MAX_VIEWPORT_DIMS and
    // GL_MAX_TEXTURE_SIZE (the per-pixel order's list heads are a texture).
    int maxImageSide = 0;
};

// Needs a current context with its GL functions loaded.
ContextLimits queryContextLimits();

// Why the context cannot render these settings; empty when it can.
std::string contextRefuses(const RenderSettings& settings, const ContextLimits& limits);

}  // namespace dovetail
