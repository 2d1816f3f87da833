#include "ui/scalpel_path_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "edit/scalpel_blade_command.h"
#include "edit/scalpel_depth_command.h"
#include "edit/scalpel_path_command.h"
#include "edit/scene_commands.h"
#include "io/scene_values.h"
#include "planning/path_view.h"
#include "scene/scene_objects.h"

namespace dovetail {
namespace {

constexpr float kPlotHeight = 150.0f;
constexpr float kSliderGrabPadding = 2.0f;  // ImGui's SliderBehavior: the grab's inset in the frame
const ImU32 kProfileColour = IM_COL32(120, 200, 255, 255);
const ImU32 kMarginColour = IM_COL32(255, 170, 40, 255);
const ImU32 kUnderColour = IM_COL32(255, 70, 60, 255);
const ImU32 kDepthColour = IM_COL32(255, 220, 60, 255);
const ImU32 kAxisColour = IM_COL32(170, 170, 170, 255);

const ScalpelPath* pathOf(const Scene& scene, ObjectId mesh) {
    for (const ScalpelPath& path : scene.scalpelPaths)
        if (path.mesh == mesh) return &path;
    return nullptr;
}

std::string meshName(const Scene& scene, ObjectId id) {
    const Mesh* mesh = findMesh(scene, id);
    return mesh ? mesh->name : "?";
}

std::string structureName(const Scene& scene, const ClearanceStructure& structure) {
    if (structure.object == kNoObjectId) return "(none)";
    if (structure.isVolume()) {
        const Volume* volume = findVolume(scene, structure.object);
        return "volume '" + (volume ? volume->name : std::string("?")) + "'";
    }
    return "mesh '" + meshName(scene, structure.object) + "'";
}

// A typed point applies on Enter.
bool pointField(const char* label, glm::dvec3& point) {
    return ImGui::InputScalarN(label, ImGuiDataType_Double, &point.x, 3, nullptr, nullptr, "%.2f",
                               ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CharsScientific);
}

ImVec2 itemCentre() {
    return ImVec2(0.5f * (ImGui::GetItemRectMin().x + ImGui::GetItemRectMax().x),
                  0.5f * (ImGui::GetItemRectMin().y + ImGui::GetItemRectMax().y));
}

// Round steps for an axis from 0 to `high`: about four of them.
double tickStep(double high) {
    const double rough = std::max(high, 1e-9) / 4.0;
    const double power = std::pow(10.0, std::floor(std::log10(rough)));
    for (double step : {1.0, 2.0, 5.0, 10.0})
        if (step * power >= rough) return step * power;
    return 10.0 * power;
}

}  // namespace

const ScalpelPath* ScalpelPathPanel::shownPath(const Scene& scene) const { return pathOf(scene, mesh_); }

void ScalpelPathPanel::draw(ViewerContext& context, const glm::dvec3* cursor) {
    worker_.poll();
    drawn_ = false;
    const Scene& scene = context.document.scene();
    if (scene.meshes.empty()) return;
    if (!pathOf(scene, mesh_)) mesh_ = scene.scalpelPaths.empty() ? kNoObjectId : scene.scalpelPaths.front().mesh;
    if (!ImGui::CollapsingHeader("Scalpel path", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::PushID("scalpel path");
    choosePath(context);
    // Each part reads the path again: an edit above may have changed or removed it.
    if (const ScalpelPath* path = pathOf(context.document.scene(), mesh_)) editPath(context, *path, cursor);
    if (const ScalpelPath* path = pathOf(context.document.scene(), mesh_)) depthSlider(context, *path);
    if (const ScalpelPath* path = pathOf(context.document.scene(), mesh_)) {
        if (path->structure.object != kNoObjectId) worker_.request(context.document.scene(), *path);
        plot(*path);
    }
    ImGui::PopID();
}

void ScalpelPathPanel::choosePath(ViewerContext& context) {
    const Scene& scene = context.document.scene();
    const std::string shown = pathOf(scene, mesh_) ? "'" + meshName(scene, mesh_) + "'" : "(none)";
    if (ImGui::BeginCombo("path of", shown.c_str())) {
        for (const ScalpelPath& path : scene.scalpelPaths) {
            ImGui::PushID(int(path.mesh));
            const std::string name = "'" + meshName(scene, path.mesh) + "'";
            if (ImGui::Selectable(name.c_str(), path.mesh == mesh_)) mesh_ = path.mesh;
            ImGui::PopID();
        }
        ImGui::EndCombo();
    }
    // A new path for a mesh that has none, from where its blade lies now.
    if (ImGui::BeginCombo("new path for", "choose a blade")) {
        for (const Mesh& mesh : scene.meshes) {
            if (pathOf(scene, mesh.id)) continue;
            ImGui::PushID(int(mesh.id));
            if (ImGui::Selectable(mesh.name.c_str()) && context.execute(EditScalpelPath::set(pathFromBlade(mesh))))
                mesh_ = mesh.id;
            ImGui::PopID();
        }
        ImGui::EndCombo();
    }
}

void ScalpelPathPanel::editPath(ViewerContext& context, const ScalpelPath& path, const glm::dvec3* cursor) {
    const Scene& scene = context.document.scene();
    ImGui::TextDisabled("entry and target in world mm");
    glm::dvec3 entry = path.entry, target = path.target;
    if (pointField("entry", entry)) context.execute(EditScalpelPath::set(withEntry(path, entry)));
    if (pointField("target", target)) context.execute(EditScalpelPath::set(withTarget(path, target)));
    ImGui::BeginDisabled(cursor == nullptr);
    if (ImGui::Button("set entry here") && cursor) context.execute(EditScalpelPath::set(withEntry(path, *cursor)));
    ImGui::SameLine();
    if (ImGui::Button("set target here") && cursor) context.execute(EditScalpelPath::set(withTarget(path, *cursor)));
    ImGui::EndDisabled();
    if (!cursor && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("the slice views' cursor (View: Slice views, F6)");

    bladeCombo(context, path);
    if (ImGui::BeginCombo("structure", structureName(scene, path.structure).c_str())) {
        ScalpelPath changed = path;
        bool chosen = false;
        if (ImGui::Selectable("(none)", path.structure.object == kNoObjectId)) {
            changed.structure = {};
            chosen = true;
        }
        for (const Volume& volume : scene.volumes) {
            ImGui::PushID(int(volume.id));
            if (ImGui::Selectable(("volume '" + volume.name + "'").c_str(), path.structure.object == volume.id)) {
                const glm::dvec2 range = volume.scalarRange();
                changed.structure = {volume.id, path.structure.threshold.value_or(0.5 * (range.x + range.y))};
                chosen = true;
            }
            ImGui::PopID();
        }
        for (const Mesh& mesh : scene.meshes) {
            if (mesh.id == path.mesh) continue;
            ImGui::PushID(int(mesh.id));
            if (ImGui::Selectable(("mesh '" + mesh.name + "'").c_str(), path.structure.object == mesh.id)) {
                changed.structure = {mesh.id, std::nullopt};
                chosen = true;
            }
            ImGui::PopID();
        }
        ImGui::EndCombo();
        if (chosen) context.execute(EditScalpelPath::set(changed));
    }
    const ImGuiInputTextFlags flags = ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CharsScientific;
    if (path.structure.isVolume()) {
        double threshold = *path.structure.threshold;
        if (ImGui::InputDouble("threshold", &threshold, 0.0, 0.0, "%.4g", flags)) {
            ScalpelPath changed = path;
            changed.structure.threshold = threshold;
            context.execute(EditScalpelPath::set(changed));
        }
    }
    double margin = path.margin;
    if (ImGui::InputDouble("margin (mm)", &margin, 0.0, 0.0, "%.3g", flags)) {
        ScalpelPath changed = path;
        changed.margin = margin;
        context.execute(EditScalpelPath::set(changed));
    }
    if (ImGui::Button("look along path")) {
        const Volume* patient = scene.volumes.empty() ? nullptr : &scene.volumes.front();
        context.execute(std::make_unique<SetCamera>(
            cameraAlongPath(path, scene.camera, patient ? patient->transform : glm::dmat4(1.0))));
    }
    lookButton_ = itemCentre();
    ImGui::SameLine();
    if (ImGui::Button("remove path")) context.execute(EditScalpelPath::remove(path.mesh));
}

// Another mesh for the path's blade: one without a path of its own, and not
// the structure the path is measured to.
void ScalpelPathPanel::bladeCombo(ViewerContext& context, const ScalpelPath& path) {
    const Scene& scene = context.document.scene();
    bladeChoices_ = nlohmann::json::object();
    const bool open = ImGui::BeginCombo("blade", meshName(scene, path.mesh).c_str());
    bladeCombo_ = itemCentre();
    if (!open) return;
    ObjectId chosen = kNoObjectId;
    for (const Mesh& mesh : scene.meshes) {
        if (mesh.id == path.mesh || pathOf(scene, mesh.id)) continue;
        if (!path.structure.isVolume() && path.structure.object == mesh.id) continue;
        ImGui::PushID(int(mesh.id));
        if (ImGui::Selectable(mesh.name.c_str())) chosen = mesh.id;
        const ImVec2 centre = itemCentre();
        bladeChoices_[mesh.name] = {centre.x, centre.y};
        ImGui::PopID();
    }
    ImGui::EndCombo();
    if (chosen != kNoObjectId && context.execute(std::make_unique<ChangeScalpelBlade>(path.mesh, chosen)))
        mesh_ = chosen;
}

void ScalpelPathPanel::depthSlider(ViewerContext& context, const ScalpelPath& path) {
    const double length = pathLength(path);
    ImGui::Text("depth %.2f of %.2f mm", path.depth, length);
    double depth = path.depth;
    const double low = 0.0;
    ImGui::SetNextItemWidth(-1.0f);
    // Unrounded: the blade goes where the pointer is, not to the shown digits.
    const bool moved = ImGui::SliderScalar("##depth", ImGuiDataType_Double, &depth, &low, &length, "%.2f mm",
                                           ImGuiSliderFlags_NoRoundToFormat);
    // A press moves the blade at once: the gesture opens before that first
    // edit, so the press and the drag after it are one undo step.
    Document& document = context.document;
    if (ImGui::IsItemActivated() && !document.gestureOpen()) document.beginGesture();
    if (moved) context.execute(std::make_unique<SetScalpelDepth>(path.mesh, std::clamp(depth, 0.0, length)));
    if (ImGui::IsItemDeactivated() && document.gestureOpen()) document.endGesture();
    sliderMin_ = ImGui::GetItemRectMin();
    sliderMax_ = ImGui::GetItemRectMax();
    grabSize_ = std::min(ImGui::GetStyle().GrabMinSize, sliderMax_.x - sliderMin_.x - 2 * kSliderGrabPadding);
    drawn_ = true;
}

void ScalpelPathPanel::plot(const ScalpelPath& path) {
    const PathProfile* profile = worker_.profile();
    if (path.structure.object == kNoObjectId) {
        ImGui::TextDisabled("choose a structure for the clearance profile");
        return;
    }
    if (!profile) {
        if (worker_.computing()) ImGui::TextDisabled("computing the clearance profile ...");
        else if (!worker_.error().empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", worker_.error().c_str());
        return;
    }
    if (profile->samples.empty()) {
        ImGui::TextDisabled("the structure is empty: no profile");
        return;
    }
    if (profile->firstDepthUnderMargin)
        ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "under the %.3g mm margin from %.2f mm deep", path.margin,
                           *profile->firstDepthUnderMargin);
    else
        ImGui::Text("never under the %.3g mm margin", path.margin);
    ImGui::TextDisabled("computed in %.2f s (off the UI thread)", worker_.lastSeconds());

    // Minimum distance (mm, up) against depth (mm, right), both from 0.
    const double length = pathLength(path);
    double highest = path.margin;
    for (const ProfileSample& sample : profile->samples) highest = std::max(highest, sample.distance);
    highest = highest > 0 ? 1.1 * highest : 1.0;
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 corner = ImGui::GetCursorScreenPos();
    const float width = ImGui::GetContentRegionAvail().x;
    constexpr float left = 34.0f, bottom = 16.0f, top = 4.0f, right = 6.0f;
    const ImVec2 low(corner.x + left, corner.y + kPlotHeight - bottom), high(corner.x + width - right, corner.y + top);
    auto at = [&](double depth, double distance) {
        return ImVec2(low.x + float(depth / length) * (high.x - low.x),
                      low.y - float(std::min(distance, highest) / highest) * (low.y - high.y));
    };
    draw->AddRectFilled(ImVec2(low.x, high.y), ImVec2(high.x, low.y), IM_COL32(20, 20, 24, 255));
    char label[32];
    const double depthStep = tickStep(length), distanceStep = tickStep(highest);
    for (double depth = 0; depth <= length + 1e-9; depth += depthStep) {
        const ImVec2 p = at(depth, 0);
        draw->AddLine(p, ImVec2(p.x, p.y + 3), kAxisColour);
        std::snprintf(label, sizeof label, "%g", depth);
        draw->AddText(ImVec2(p.x - 6, p.y + 2), kAxisColour, label);
    }
    for (double distance = 0; distance <= highest + 1e-9; distance += distanceStep) {
        const ImVec2 p = at(0, distance);
        draw->AddLine(ImVec2(p.x - 3, p.y), p, kAxisColour);
        std::snprintf(label, sizeof label, "%g", distance);
        draw->AddText(ImVec2(corner.x, p.y - 7), kAxisColour, label);
    }
    draw->AddLine(at(0, 0), at(length, 0), kAxisColour);
    draw->AddLine(at(0, 0), at(0, highest), kAxisColour);
    draw->AddLine(at(0, path.margin), at(length, path.margin), kMarginColour, 1.0f);
    std::vector<ImVec2> points;
    for (const ProfileSample& sample : profile->samples) points.push_back(at(sample.depth, sample.distance));
    draw->AddPolyline(points.data(), int(points.size()), kProfileColour, 0, 1.5f);
    if (profile->firstDepthUnderMargin) {
        const ImVec2 p = at(*profile->firstDepthUnderMargin, path.margin);
        draw->AddLine(ImVec2(p.x, low.y), ImVec2(p.x, high.y), kUnderColour, 1.5f);
        draw->AddCircleFilled(p, 3.5f, kUnderColour);
    }
    const ImVec2 now = at(path.depth, 0);
    draw->AddLine(ImVec2(now.x, low.y), ImVec2(now.x, high.y), kDepthColour, 1.0f);
    draw->AddText(ImVec2(high.x - 110, high.y + 2), kAxisColour, "distance (mm)");
    draw->AddText(ImVec2(high.x - 70, low.y - 16), kAxisColour, "depth (mm)");
    ImGui::Dummy(ImVec2(width, kPlotHeight));
}

nlohmann::json ScalpelPathPanel::stateJson(const Scene& scene, double pixelsPerUnit) const {
    nlohmann::json state;
    const ScalpelPath* path = shownPath(scene);
    if (!path) return state;
    state["mesh"] = meshName(scene, path->mesh);
    if (const Mesh* blade = findMesh(scene, path->mesh)) state["blade_transform"] = transformJson(blade->transform);
    state["entry"] = {path->entry.x, path->entry.y, path->entry.z};
    state["target"] = {path->target.x, path->target.y, path->target.z};
    state["depth"] = path->depth;
    state["length"] = pathLength(*path);
    state["margin"] = path->margin;
    state["computing"] = worker_.computing();
    if (const PathProfile* profile = worker_.profile()) {
        state["profile_samples"] = profile->samples.size();
        state["first_depth_under_margin"] =
            profile->firstDepthUnderMargin ? nlohmann::json(*profile->firstDepthUnderMargin) : nlohmann::json();
        state["profile_seconds"] = worker_.lastSeconds();
    }
    if (drawn_) {
        // Where a press puts depth 0 and the full length (ImGui's slider: the
        // grab's centre runs between the frame's ends less the padding and half a grab).
        const float zero = sliderMin_.x + kSliderGrabPadding + 0.5f * grabSize_;
        const float full = sliderMax_.x - kSliderGrabPadding - 0.5f * grabSize_;
        const float middle = 0.5f * (sliderMin_.y + sliderMax_.y);
        state["slider"] = {{"zero", {zero * pixelsPerUnit, middle * pixelsPerUnit}},
                           {"full", {full * pixelsPerUnit, middle * pixelsPerUnit}}};
        state["look_along_button"] = {lookButton_.x * pixelsPerUnit, lookButton_.y * pixelsPerUnit};
        state["blade_combo"] = {bladeCombo_.x * pixelsPerUnit, bladeCombo_.y * pixelsPerUnit};
        // The open combo's choices, each at its centre.
        nlohmann::json choices = nlohmann::json::object();
        for (const auto& [name, at] : bladeChoices_.items())
            choices[name] = {at[0].get<double>() * pixelsPerUnit, at[1].get<double>() * pixelsPerUnit};
        state["blade_choices"] = choices;
    }
    return state;
}

}  // namespace dovetail
