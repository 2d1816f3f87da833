#include "ui/planning_tools.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "ui/measurement_panel.h"
#include "ui/planning_overlay.h"
#include "ui/planning_state.h"

namespace dovetail {

// Landmarks belong to the selected mesh: choosing another one under Meshes
// while picking starts its pairs.
void PlanningTools::followSelection(const ViewerContext& context) {
    if (pick_.tool() == PickTool::Landmark && pick_.mesh() != context.selectedMesh)
        pick_.start(PickTool::Landmark, context.selectedMesh);
}

void PlanningTools::keys(ViewerContext& context, const FrameInput& input) {
    auto toggle = [&](PickTool tool) {
        if (pick_.tool() == tool) pick_.stop();
        else pick_.start(tool, context.selectedMesh);
        click_.cancel();
    };
    if (input.pressed(GLFW_KEY_L)) toggle(PickTool::Landmark);
    if (input.pressed(GLFW_KEY_D)) toggle(PickTool::Distance);
    if (input.pressed(GLFW_KEY_A)) toggle(PickTool::Angle);
    if (input.pressed(GLFW_KEY_ESCAPE) && pick_.active()) {
        pick_.escape();
        click_.cancel();
    }
    followSelection(context);
}

void PlanningTools::release(ViewerContext& context, const ScreenView& view, const ImageArea& area) {
    if (!click_.held()) return;
    const ImVec2 at = pressedAt();
    if (!click_.release() || !pick_.active()) return;
    PickOutcome outcome = pick_.click(context.document.scene(), view, area.toPixel(at));
    if (outcome.command) context.execute(std::move(outcome.command));
}

void PlanningTools::drawPanels(ViewerContext& context) {
    followSelection(context);
    landmarks_.draw(context, pick_);
    drawMeasurementPanel(context, pick_);
    if (!pick_.message().empty()) {  // wrapped at the panel's edge: a long refusal is read whole
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.35f, 1.0f), "%s", pick_.message().c_str());
        ImGui::PopTextWrapPos();
    }
}

void PlanningTools::drawOverlay(ImDrawList* draw, const ViewerContext& context, const ScreenView& view,
                                const ImageArea& area) const {
    drawPlanningOverlay(draw, context.document.scene(), view, area, pick_);
}

nlohmann::json PlanningTools::state(const ViewerContext& context, const ScreenView& view, double imageLeft,
                                    double pixelsPerUnit) const {
    nlohmann::json state = planningStateJson(context.document.scene(), view, imageLeft, pick_);
    state["landmark_panel"] = landmarks_.state(context, pixelsPerUnit);
    state["pick"]["message"] = pick_.message();
    return state;
}

}  // namespace dovetail
