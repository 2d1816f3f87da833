#include "ui/volume_panel.h"

#include <stdexcept>

#include <imgui.h>

#include "edit/scene_commands.h"
#include "scene/transfer_presets.h"

namespace dovetail {

void VolumePanel::presets(ViewerContext& context, const Volume& volume) {
    if (!ImGui::BeginCombo("preset", "apply a preset...")) return;
    for (const TransferPresetInfo& info : transferPresets()) {
        const bool window = info.preset == TransferPreset::FileWindow;
        const bool usable = !window || volume.windowWidth > 0.0;
        std::string label = info.name;
        if (window)
            label += usable ? " (" + std::to_string(int(volume.windowCenter)) + " / " +
                                  std::to_string(int(volume.windowWidth)) + ")"
                            : " (the file gives none)";
        if (ImGui::Selectable(label.c_str(), false, usable ? 0 : ImGuiSelectableFlags_Disabled)) {
            try {
                TransferFunction function = window ? windowTransfer(volume.windowCenter, volume.windowWidth)
                                                   : transferPreset(info.preset, volume.scalarRange());
                context.execute(std::make_unique<SetVolumeTransferFunction>(volume.id, function));
                // A shaded preset turns shading on; the others leave it as it is.
                VolumeShading shading = presetShading(info.preset);
                if (shading.enabled) context.execute(std::make_unique<SetVolumeShading>(volume.id, shading));
            } catch (const std::invalid_argument& error) {
                context.messages.error(error.what());
            }
        }
    }
    ImGui::EndCombo();
}

void VolumePanel::shading(ViewerContext& context, const Volume& volume) {
    VolumeShading shading = volume.shading;
    if (ImGui::Checkbox("shading", &shading.enabled))
        context.execute(std::make_unique<SetVolumeShading>(volume.id, shading));
    if (!shading.enabled) return;
    // One slider per term; a drag is one gesture (one undo step).
    auto slider = [&](const char* label, double& value, double lowest, double highest, const char* format) {
        if (ImGui::SliderScalar(label, ImGuiDataType_Double, &value, &lowest, &highest, format))
            context.execute(std::make_unique<SetVolumeShading>(volume.id, shading));
        followItemGesture(context.document);
    };
    slider("ambient", shading.ambient, 0.0, 1.0, "%.2f");
    slider("diffuse", shading.diffuse, 0.0, 1.0, "%.2f");
    slider("specular", shading.specular, 0.0, 1.0, "%.2f");
    slider("shininess", shading.shininess, 1.0, 100.0, "%.0f");
}

void VolumePanel::draw(ViewerContext& context, const FrameInput& input) {
    editor_.clearCanvases();
    const Scene& scene = context.document.scene();
    if (scene.volumes.empty()) return;
    if (!ImGui::CollapsingHeader("Volumes", ImGuiTreeNodeFlags_DefaultOpen)) return;
    for (size_t i = 0; i < scene.volumes.size(); ++i) {
        const Volume& volume = scene.volumes[i];
        ImGui::PushID(static_cast<int>(volume.id));
        if (ImGui::TreeNodeEx(volume.name.c_str(), i == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
            bool visible = volume.visible;
            if (ImGui::Checkbox("visible", &visible))
                context.execute(std::make_unique<SetVolumeVisibility>(volume.id, visible));
            double scale = volume.opacityScale;
            const double lowest = 0.0, highest = 4.0;
            if (ImGui::SliderScalar("opacity scale", ImGuiDataType_Double, &scale, &lowest, &highest, "%.3f"))
                context.execute(std::make_unique<SetVolumeOpacityScale>(volume.id, scale));
            followItemGesture(context.document);
            shading(context, volume);
            presets(context, *findVolume(context.document.scene(), volume.id));
            editor_.draw(context, *findVolume(context.document.scene(), volume.id), input);
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
}

}  // namespace dovetail
