#pragma once
// The plan's points over the 3D view (ImGui's draw list: no GL), projected
// with the view's camera: landmark pairs (the patient's point, the mesh's
// point where the mesh now puts it, the line between, the pair's number),
// measurements (points, lines, the value in mm or degrees) and the points a
// pick has placed so far.
#include <imgui.h>

#include "ui/handles_overlay.h"
#include "ui/pick_mode.h"

namespace dovetail {

void drawPlanningOverlay(ImDrawList* draw, const Scene& scene, const ScreenView& view, const ImageArea& area,
                         const PickMode& pick);

}  // namespace dovetail
