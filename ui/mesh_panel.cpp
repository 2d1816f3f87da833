#include "ui/mesh_panel.h"

#include <string>

#include <imgui.h>

#include "edit/scene_commands.h"
#include "scene/scene_objects.h"

namespace dovetail {
namespace {

void selectionCombo(ViewerContext& context) {
    const Scene& scene = context.document.scene();
    const Mesh* selected = findMesh(scene, context.selectedMesh);
    if (ImGui::BeginCombo("mesh", selected ? selected->name.c_str() : "(none)")) {
        if (ImGui::Selectable("(none)", selected == nullptr)) context.selectedMesh = kNoObjectId;
        for (const Mesh& mesh : scene.meshes) {
            ImGui::PushID(static_cast<int>(mesh.id));
            if (ImGui::Selectable(mesh.name.c_str(), mesh.id == context.selectedMesh)) context.selectedMesh = mesh.id;
            ImGui::PopID();
        }
        ImGui::EndCombo();
    }
}

void appearance(ViewerContext& context, const Mesh& mesh) {
    bool visible = mesh.visible;
    if (ImGui::Checkbox("visible", &visible))
        context.execute(std::make_unique<SetMeshVisibility>(mesh.id, visible));
    ImGui::SameLine();
    MeshAppearance look{mesh.color, mesh.lit};
    if (ImGui::Checkbox("lit", &look.lit)) context.execute(std::make_unique<SetMeshAppearance>(mesh.id, look));
    look = {mesh.color, mesh.lit};
    if (ImGui::ColorEdit3("colour", &look.color.x)) context.execute(std::make_unique<SetMeshAppearance>(mesh.id, look));
    followItemGesture(context.document);
    look = {mesh.color, mesh.lit};
    if (ImGui::SliderFloat("opacity", &look.color.a, 0.0f, 1.0f, "%.3f"))
        context.execute(std::make_unique<SetMeshAppearance>(mesh.id, look));
    followItemGesture(context.document);
}

void handleSettings(ViewerContext& context, const Mesh& mesh) {
    const Scene& scene = context.document.scene();
    HandleSettings& settings = context.handles;
    std::vector<std::string> names = {"world", "mesh-local"};
    for (const Volume& volume : scene.volumes) names.push_back("patient (LPS) of '" + volume.name + "'");
    int current = settings.frame == FrameChoice::World       ? 0
                  : settings.frame == FrameChoice::MeshLocal ? 1
                                                             : 2 + static_cast<int>(settings.volume);
    if (current >= static_cast<int>(names.size())) current = 0;
    if (ImGui::BeginCombo("axes", names[current].c_str())) {
        for (int i = 0; i < static_cast<int>(names.size()); ++i)
            if (ImGui::Selectable(names[i].c_str(), i == current)) {
                settings.frame = i == 0 ? FrameChoice::World : i == 1 ? FrameChoice::MeshLocal : FrameChoice::VolumePatient;
                settings.volume = i >= 2 ? static_cast<size_t>(i - 2) : 0;
            }
        ImGui::EndCombo();
    }
    if (ImGui::RadioButton("pivot at the centre", !settings.typedPivot)) settings.typedPivot = false;
    ImGui::SameLine();
    if (ImGui::RadioButton("typed", settings.typedPivot)) {
        if (!settings.typedPivot) settings.pivot = meshCentre(mesh);  // start from where it was
        settings.typedPivot = true;
    }
    if (settings.typedPivot)
        ImGui::InputScalarN("pivot (world mm)", ImGuiDataType_Double, &settings.pivot.x, 3, nullptr, nullptr, "%.3f");
    ImGui::Checkbox("snap (hold Shift to drag freely)", &settings.snapping.enabled);
    ImGui::SetNextItemWidth(90);
    ImGui::InputDouble("mm", &settings.snapping.stepMm, 0.0, 0.0, "%.3g");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90);
    ImGui::InputDouble("deg", &settings.snapping.stepDegrees, 0.0, 0.0, "%.3g");
    if (!(settings.snapping.stepMm > 0.0)) settings.snapping.stepMm = 1.0;
    if (!(settings.snapping.stepDegrees > 0.0)) settings.snapping.stepDegrees = 5.0;
}

void pose(ViewerContext& context, const Mesh& mesh) {
    const Scene& scene = context.document.scene();
    AxisFrame frame = poseFrame(scene, context.handles);
    ImGui::TextDisabled("pose in %s", poseFrameName(scene, context.handles).c_str());
    Pose shown = poseInFrame(mesh.transform, frame);
    // Typed values apply on Enter, each one command.
    const ImGuiInputTextFlags flags = ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CharsScientific;
    Pose typed = shown;
    bool changed = ImGui::InputScalarN("position (mm)", ImGuiDataType_Double, &typed.positionMm.x, 3, nullptr, nullptr,
                                       "%.4f", flags);
    changed |= ImGui::InputScalarN("rotation (deg)", ImGuiDataType_Double, &typed.rotationDegrees.x, 3, nullptr,
                                   nullptr, "%.4f", flags);
    if (changed && (typed.positionMm != shown.positionMm || typed.rotationDegrees != shown.rotationDegrees))
        context.execute(std::make_unique<SetMeshPose>(mesh.id, transformWithPose(mesh.transform, typed, frame)));
}

}  // namespace

void drawMeshPanel(ViewerContext& context) {
    if (context.document.scene().meshes.empty()) return;
    if (!ImGui::CollapsingHeader("Meshes", ImGuiTreeNodeFlags_DefaultOpen)) return;
    selectionCombo(context);
    const Mesh* mesh = findMesh(context.document.scene(), context.selectedMesh);
    if (!mesh) return;
    ImGui::PushID(static_cast<int>(mesh->id));
    appearance(context, *mesh);
    // Each section reads the mesh again: an edit above may have changed it.
    mesh = findMesh(context.document.scene(), context.selectedMesh);
    ImGui::Separator();
    ImGui::TextDisabled("handles");
    handleSettings(context, *mesh);
    pose(context, *mesh);
    ImGui::PopID();
}

}  // namespace dovetail
