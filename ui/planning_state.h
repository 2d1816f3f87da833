#pragma once
// The planning tools' part of the viewer's state file (--state-file, for the
// window tests): the pick mode, the landmark pairs and the measurements, each
// point in world mm and where it is drawn in window pixels.
#include <nlohmann/json.hpp>

#include "ui/pick_mode.h"

namespace dovetail {

// `imageLeft`: the image's left edge in window pixels (the panel's width).
nlohmann::json planningStateJson(const Scene& scene, const ScreenView& view, double imageLeft, const PickMode& pick);

const char* pickToolName(PickTool tool);  // "off", "landmark", "distance", "angle"

}  // namespace dovetail
