#pragma once
// The measurements panel (ImGui): distance and angle markups placed by
// picking in the view (D, A), each listed with its value and a delete.
#include "ui/pick_mode.h"
#include "ui/viewer_context.h"

namespace dovetail {

void drawMeasurementPanel(ViewerContext& context, PickMode& pick);

}  // namespace dovetail
