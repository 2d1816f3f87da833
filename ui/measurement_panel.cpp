#include "ui/measurement_panel.h"

#include <cstdio>
#include <string>

#include <imgui.h>

#include "edit/plan_commands.h"
#include "planning/measurements.h"
#include "ui/name_field.h"

namespace dovetail {
namespace {

void toolButton(PickMode& pick, PickTool tool, const char* label, const char* stopLabel) {
    const bool on = pick.tool() == tool;
    if (ImGui::Button(on ? stopLabel : label)) {
        if (on) pick.stop();
        else pick.start(tool);
    }
}

}  // namespace

void drawMeasurementPanel(ViewerContext& context, PickMode& pick) {
    if (!ImGui::CollapsingHeader("Measurements", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::PushID("measurements");
    toolButton(pick, PickTool::Distance, "Distance (D)", "Stop (Esc)##distance");
    ImGui::SameLine();
    toolButton(pick, PickTool::Angle, "Angle (A)", "Stop (Esc)##angle");
    if (pick.tool() == PickTool::Distance || pick.tool() == PickTool::Angle)
        ImGui::TextWrapped("%s", pick.prompt(context.document.scene()).c_str());
    const std::vector<Measurement> measurements = context.document.scene().plan.measurements;  // a delete edits the list
    for (const Measurement& measurement : measurements) {
        ImGui::PushID(measurement.name.c_str());
        if (ImGui::SmallButton("delete")) context.execute(std::make_unique<EditMeasurement>(PlanEdit::Remove, measurement));
        ImGui::SameLine();
        if (std::string name = measurement.name; nameField(name))
            context.execute(std::make_unique<RenameMeasurement>(measurement.name, name));
        ImGui::SameLine();
        char value[64];
        std::snprintf(value, sizeof value, "%.2f %s", measurementValue(measurement), measurementUnit(measurement));
        ImGui::TextUnformatted(value);
        ImGui::PopID();
    }
    if (measurements.empty()) {  // wrapped at the panel's edge, as the prompt above
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("none: D or A, then click the points in the view");
        ImGui::PopTextWrapPos();
    }
    ImGui::PopID();
}

}  // namespace dovetail
