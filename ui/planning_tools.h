#pragma once
// The planning tools in the viewer's window (ImGui): the pick mode's keys
// (L: landmarks of the selected mesh, D: a distance, A: an angle; Esc drops
// the pending points, then leaves the mode), its clicks in the image, the
// landmark and measurement panels and their overlay. The window calls these
// few entry points; the logic is in ui/pick_mode.h and
// ui/landmark_registration.h.
#include <nlohmann/json.hpp>
#include <imgui.h>

#include "ui/handles_overlay.h"
#include "ui/input_queue.h"
#include "ui/landmark_panel.h"
#include "ui/pick_mode.h"

namespace dovetail {

class PlanningTools {
public:
    // A tool is on: a left click in the image places a point (a drag still orbits).
    bool picking() const { return pick_.active(); }
    void keys(ViewerContext& context, const FrameInput& input);

    // A left press in the image while picking (ImGui coordinates).
    void press(const ImVec2& at) { click_.press({at.x, at.y}); }
    // While held: true once the cursor leaves the click's slop; the camera
    // then orbits from pressedAt().
    bool becameDrag(const ImVec2& at) { return click_.becameDrag({at.x, at.y}); }
    ImVec2 pressedAt() const { return ImVec2(float(click_.pressedAt().x), float(click_.pressedAt().y)); }
    bool pressHeld() const { return click_.held(); }
    // The left release: a click picks through the pixel pressed on.
    void release(ViewerContext& context, const ScreenView& view, const ImageArea& area);

    void drawPanels(ViewerContext& context);
    void drawOverlay(ImDrawList* draw, const ViewerContext& context, const ScreenView& view, const ImageArea& area) const;
    nlohmann::json state(const ViewerContext& context, const ScreenView& view, double imageLeft,
                         double pixelsPerUnit) const;

private:
    void followSelection(const ViewerContext& context);
    PickMode pick_;
    ClickOrDrag click_;
    LandmarkPanel landmarks_;
};

}  // namespace dovetail
