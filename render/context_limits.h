#pragma once
// What the current GL context can give, asked once it exists and before any
// volume is uploaded, so that settings it cannot render are refused up front
// (exit 2 with the reason) instead of failing after the scene is loaded: by
// dovetail render for its settings, by the viewer for its command line (a
// plan opened in the window is lowered to the limits instead, and says so).
#include <string>
#include <vector>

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

// For a plan the viewer opens anyway: the samples and the image's sides
// lowered to what the context gives. What was lowered, a line each (for the
// window's messages); none when the context gives what the plan asks.
std::vector<std::string> clampToContext(RenderSettings& settings, const ContextLimits& limits);

}  // namespace dovetail
