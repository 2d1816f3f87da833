#pragma once
#include <functional>
#include <string>

#include "scene/render_settings.h"

namespace dovetail {

struct ViewerOptions {
    std::string scenePath;
    std::string screenshot;  // written after `frames` frames, when given
    int frames = 0;          // 0: until the window closes
    bool verbose = false;    // say on stderr when a frame is rendered, and when it then waits for input
    // Why the window's GL context cannot render these settings (empty when it
    // can); asked once the context exists and whenever the panel changes them.
    std::function<std::string(const RenderSettings&)> contextRefuses;
};

// Opens the window; returns the exit code.
int runViewer(const ViewerOptions& options);

}  // namespace dovetail
