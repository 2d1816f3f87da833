#include "ui/clearance_panel.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>

#include "edit/clearance_setups_command.h"
#include "scene/scene_objects.h"

namespace dovetail {
namespace {

ImU32 bandColorU32(const glm::vec3& color) {
    return IM_COL32(int(255 * color.r), int(255 * color.g), int(255 * color.b), 255);
}

// A structure the add form offers: a volume (with a threshold) or a mesh.
struct StructureChoice {
    ObjectId object;
    bool volume;
    std::string label;
};

std::vector<StructureChoice> structureChoices(const Scene& scene, ObjectId mesh) {
    std::vector<StructureChoice> choices;
    for (const Volume& volume : scene.volumes) choices.push_back({volume.id, true, "volume '" + volume.name + "'"});
    for (const Mesh& other : scene.meshes)
        if (other.id != mesh) choices.push_back({other.id, false, "mesh '" + other.name + "'"});
    return choices;
}

}  // namespace

bool ClearancePanel::update(const Document& document) {
    if (&document != document_) {
        view_ = ClearanceView{};
        view_.background(true);  // a volume's distance transform off the UI thread
        document_ = &document;
        addMesh_ = addStructure_ = 0;
    }
    for (const auto& [id, change] : document.changes().objects())
        if (contains(change, Change::Geometry)) view_.forget(id);
    return view_.update(document.scene());
}

void ClearancePanel::draw(ViewerContext& context) {
    const Scene& scene = context.document.scene();
    if (!ImGui::CollapsingHeader("Clearance", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::PushID("clearance");
    const BandColors colors;
    for (size_t i = 0; i < view_.shown().size() && i < scene.clearances.size(); ++i) {
        const ShownClearance& shown = view_.shown()[i];
        ImGui::PushID(static_cast<int>(i));
        ImGui::Separator();
        if (shown.pending) {
            ImGui::TextWrapped("%s: computing the distance transform ...", shown.report.mesh.empty()
                                                                                ? "clearance"
                                                                                : shown.report.mesh.c_str());
        } else if (!shown.error.empty()) {
            ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.3f, 1.0f), "%s", shown.error.c_str());
        } else {
            const ClearanceReport& report = shown.report;
            std::string structure = report.structure;
            if (report.what.isVolume()) structure += " >= " + std::to_string(int(*report.what.threshold));
            ImGui::TextWrapped("%s to %s", report.mesh.c_str(), structure.c_str());
            if (report.result.found) {
                ImGui::Text("minimum %.2f mm", report.result.minimum);
                ImGui::SameLine();
                ImGui::TextDisabled("(%.1f ms)", shown.updateMs);
                const auto& counts = report.result.bandCounts;
                ImGui::TextColored(ImVec4(colors.red.r, colors.red.g, colors.red.b, 1), "%zu red", counts[0]);
                ImGui::SameLine();
                ImGui::TextColored(ImVec4(colors.amber.r, colors.amber.g, colors.amber.b, 1), "%zu amber", counts[1]);
                ImGui::SameLine();
                ImGui::TextColored(ImVec4(colors.green.r, colors.green.g, colors.green.b, 1), "%zu green vertices",
                                   counts[2]);
            } else {
                ImGui::TextDisabled("the structure is empty");
            }
        }
        // Band limits: a drag is one undo step (followItemGesture).
        ClearanceBands bands = scene.clearances[i].bands;
        float limits[2] = {float(bands.redBelow), float(bands.amberBelow)};
        if (ImGui::DragFloat2("red, amber below", limits, 0.05f, 0.0f, 100.0f, "%.2f mm")) {
            std::vector<ClearanceSetup> setups = scene.clearances;
            setups[i].bands.redBelow = std::max(0.0f, limits[0]);
            setups[i].bands.amberBelow = std::max(setups[i].bands.redBelow, double(limits[1]));
            context.execute(std::make_unique<SetClearances>(setups));
        }
        followItemGesture(context.document);
        if (ImGui::SmallButton("remove")) {
            std::vector<ClearanceSetup> setups = scene.clearances;
            setups.erase(setups.begin() + static_cast<std::ptrdiff_t>(i));
            context.execute(std::make_unique<SetClearances>(setups));
        }
        ImGui::PopID();
    }
    if (view_.lastFieldMs() > 0.0) ImGui::TextDisabled("distance transform built in %.0f ms", view_.lastFieldMs());
    ImGui::Separator();
    addForm(context);
    ImGui::PopID();
}

void ClearancePanel::addForm(ViewerContext& context) {
    const Scene& scene = context.document.scene();
    if (scene.meshes.empty()) return;
    addMesh_ = std::min(addMesh_, int(scene.meshes.size()) - 1);
    const Mesh& mesh = scene.meshes[size_t(addMesh_)];
    if (ImGui::BeginCombo("from mesh", mesh.name.c_str())) {
        for (int m = 0; m < int(scene.meshes.size()); ++m) {
            ImGui::PushID(m);
            if (ImGui::Selectable(scene.meshes[size_t(m)].name.c_str(), m == addMesh_)) addMesh_ = m;
            ImGui::PopID();
        }
        ImGui::EndCombo();
    }
    const std::vector<StructureChoice> choices = structureChoices(scene, scene.meshes[size_t(addMesh_)].id);
    if (choices.empty()) return;
    addStructure_ = std::min(addStructure_, int(choices.size()) - 1);
    if (ImGui::BeginCombo("to", choices[size_t(addStructure_)].label.c_str())) {
        for (int c = 0; c < int(choices.size()); ++c) {
            ImGui::PushID(c);
            if (ImGui::Selectable(choices[size_t(c)].label.c_str(), c == addStructure_)) addStructure_ = c;
            ImGui::PopID();
        }
        ImGui::EndCombo();
    }
    const StructureChoice& choice = choices[size_t(addStructure_)];
    if (choice.volume) ImGui::InputFloat("threshold", &addThreshold_, 10.0f, 100.0f, "%.1f");
    if (ImGui::Button("Add clearance")) {
        ClearanceSetup setup;
        setup.mesh = scene.meshes[size_t(addMesh_)].id;
        setup.structure.object = choice.object;
        if (choice.volume) setup.structure.threshold = double(addThreshold_);
        std::vector<ClearanceSetup> setups = scene.clearances;
        setups.push_back(setup);
        context.execute(std::make_unique<SetClearances>(setups));
    }
}

void ClearancePanel::drawOverlay(ImDrawList* draw, const ScreenView& view, const ImageArea& area) const {
    for (const ShownClearance& shown : view_.shown()) {
        const ClearanceResult& result = shown.report.result;
        if (!shown.error.empty() || !result.found) continue;
        const PixelPoint from = view.project(result.meshPoint), to = view.project(result.structurePoint);
        if (!(from.depth > 0 && to.depth > 0)) continue;  // behind the eye
        const ImVec2 a = area.fromPixel(from.pixel), b = area.fromPixel(to.pixel);
        const ImU32 color = bandColorU32(bandColor(VertexBands{{}, shown.setup.bands, {}}, result.minimum));
        draw->AddLine(a, b, IM_COL32(0, 0, 0, 200), 4.0f);
        draw->AddLine(a, b, color, 2.0f);
        draw->AddCircleFilled(a, 3.5f, color);
        draw->AddCircleFilled(b, 3.5f, IM_COL32(255, 255, 255, 230));
        char label[32];
        std::snprintf(label, sizeof(label), "%.2f mm", result.minimum);
        const ImVec2 middle(0.5f * (a.x + b.x) + 6.0f, 0.5f * (a.y + b.y) - 6.0f);
        draw->AddText(ImVec2(middle.x + 1, middle.y + 1), IM_COL32(0, 0, 0, 255), label);
        draw->AddText(middle, IM_COL32(255, 255, 255, 255), label);
    }
}

nlohmann::json ClearancePanel::stateJson(const ScreenView& view, int left) const {
    nlohmann::json list = nlohmann::json::array();
    for (const ShownClearance& shown : view_.shown()) {
        nlohmann::json entry = {{"mesh", shown.report.mesh}, {"structure", shown.report.structure},
                                {"error", shown.error}, {"pending", shown.pending}, {"update_ms", shown.updateMs},
                                {"field_ms", view_.lastFieldMs()}};
        const ClearanceResult& result = shown.report.result;
        if (shown.error.empty() && result.found) {
            entry["minimum"] = result.minimum;
            entry["band_counts"] = {result.bandCounts[0], result.bandCounts[1], result.bandCounts[2]};
            auto pixel = [&](const glm::dvec3& world) {
                glm::dvec2 p = view.project(world).pixel;
                return nlohmann::json::array({p.x + left, p.y});
            };
            entry["mesh_point"] = pixel(result.meshPoint);
            entry["structure_point"] = pixel(result.structurePoint);
        }
        list.push_back(entry);
    }
    return list;
}

}  // namespace dovetail
