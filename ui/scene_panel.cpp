#include "ui/scene_panel.h"

#include <imgui.h>

#include "scene/transform.h"

namespace dovetail {

ScenePanel::ScenePanel(const Scene& scene) {
    for (const Mesh& mesh : scene.meshes) placements_.push_back({mesh.transform});
}

bool ScenePanel::draw(Scene& scene, const FrameStats& stats) {
    bool changed = false;
    // A column of its own at the left, so it never covers the image.
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(float(kPanelWidth), ImGui::GetIO().DisplaySize.y), ImGuiCond_Always);
    ImGui::Begin("Dovetail", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::Text("%.1f ms per frame", stats.frameMs());
    changed |= ImGui::SliderInt("slices", &scene.render.slices, 8, 1024);
    int msaa = scene.render.msaa;
    const char* sampleNames[] = {"1", "2", "4", "8"};
    int sampleIndex = msaa >= 8 ? 3 : msaa >= 4 ? 2 : msaa >= 2 ? 1 : 0;
    if (ImGui::Combo("msaa", &sampleIndex, sampleNames, 4)) {
        scene.render.msaa = 1 << sampleIndex;
        changed = true;
    }
    const char* orderNames[] = {"none", "bsp", "adaptive", "per-pixel"};
    int order = static_cast<int>(scene.render.intraSlabOrder);
    if (ImGui::Combo("order", &order, orderNames, 4)) {
        scene.render.intraSlabOrder = static_cast<IntraSlabOrder>(order);
        changed = true;
    }
    // The per-pixel lists are per pixel: they need multisampling off.
    if (scene.render.intraSlabOrder == IntraSlabOrder::PerPixel) scene.render.msaa = 1;
    if (stats.bspTreesBuilt) {
        lastBuildMs_ = stats.bspBuildMs;
        lastTreesBuilt_ = stats.bspTreesBuilt;
    }
    if (scene.render.intraSlabOrder == IntraSlabOrder::Bsp || scene.render.intraSlabOrder == IntraSlabOrder::Adaptive) {
        ImGui::Text("bsp: %d groups, %zu pieces", stats.bspGroups, stats.trianglesAfterSplit);
        ImGui::Text("last build: %d trees, %.1f ms", lastTreesBuilt_, lastBuildMs_);
    }
    if (scene.render.intraSlabOrder == IntraSlabOrder::Adaptive)
        ImGui::Text("adaptive: %d slabs sorted, bound left %.4f", stats.slabsSorted, stats.largestUnsortedBound);
    if (std::string report = fragmentListReport(stats); !report.empty())
        ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.3f, 1.0f), "%s", report.c_str());
    changed |= ImGui::Checkbox("slab attenuation correction", &scene.render.attenuationCorrection);
    if (!scene.meshes.empty()) {
        ImGui::Separator();
        if (ImGui::BeginCombo("mesh", scene.meshes[selected_].name.c_str())) {
            for (int i = 0; i < static_cast<int>(scene.meshes.size()); ++i)
                if (ImGui::Selectable(scene.meshes[i].name.c_str(), i == selected_)) selected_ = i;
            ImGui::EndCombo();
        }
        Mesh& mesh = scene.meshes[selected_];
        MeshPlacement& placement = placements_[selected_];
        bool moved = ImGui::DragFloat3("move (mm)", &placement.translate.x, 0.5f);
        moved |= ImGui::DragFloat3("turn (deg)", &placement.rotateDegrees.x, 0.5f);
        changed |= ImGui::ColorEdit4("colour", &mesh.color.x);
        if (moved) {
            // Turn about the mesh's own origin, then move in world axes.
            glm::dmat4 edit = composeTransform(glm::dvec3(placement.translate),
                                               glm::dvec3(placement.rotateDegrees), glm::dvec3(1.0));
            glm::dvec3 origin(placement.base[3]);
            glm::dmat4 toOrigin = composeTransform(-origin, glm::dvec3(0.0), glm::dvec3(1.0));
            glm::dmat4 back = composeTransform(origin, glm::dvec3(0.0), glm::dvec3(1.0));
            mesh.transform = back * edit * toOrigin * placement.base;
            changed = true;
        }
    }
    ImGui::End();
    return changed;
}

}  // namespace dovetail
