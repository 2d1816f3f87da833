#include "ui/landmark_panel.h"

#include <string>

#include "edit/plan_commands.h"
#include "scene/scene_objects.h"
#include "ui/landmark_registration.h"
#include "ui/name_field.h"

namespace dovetail {
namespace {

ImVec4 lastItemBox() {
    const ImVec2 low = ImGui::GetItemRectMin(), high = ImGui::GetItemRectMax();
    return ImVec4(low.x, low.y, high.x, high.y);
}

nlohmann::json boxJson(const ImVec4& box) { return {box.x, box.y, box.z, box.w}; }

const ImVec4 kRefusalColour(1.0f, 0.55f, 0.35f, 1.0f);

// One pair: its points as numbers (applied on Enter, each a move of the pair),
// a button to pick each side again in the view, its residuals, delete.
// `buttons` gets the pick buttons' boxes.
void pairRow(ViewerContext& context, PickMode& pick, const LandmarkRow& row, size_t number, nlohmann::json& buttons) {
    const LandmarkPair& pair = row.pair;
    ImGui::PushID(pair.name.c_str());
    ImGui::Text("%zu", number);
    ImGui::SameLine();
    if (std::string name = pair.name; nameField(name))
        context.execute(std::make_unique<RenameLandmark>(pair.name, name));
    ImGui::SameLine();
    const bool remove = ImGui::SmallButton("delete");
    ImGui::PushTextWrapPos(0.0f);  // the residuals wrap at the panel's edge
    if (row.fitResidual) ImGui::TextDisabled("residual %.3f mm after the fit, %.2f now", *row.fitResidual, row.distanceNow);
    else ImGui::TextDisabled("%.2f mm apart now", row.distanceNow);
    ImGui::PopTextWrapPos();
    const ImGuiInputTextFlags flags = ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CharsScientific;
    LandmarkPair typed = pair;
    // "pick again": one side placed again by a click in the view (a mis-click mended).
    const std::optional<LandmarkReplacing>& replacing = pick.replacing();
    ImGui::TextDisabled("pick again:");
    for (const auto& [side, key] : {std::pair{LandmarkSide::Patient, "patient"}, std::pair{LandmarkSide::Mesh, "mesh"}}) {
        ImGui::SameLine();
        const bool waiting = replacing && replacing->name == pair.name && replacing->side == side;
        ImGui::PushID(key);
        if (ImGui::SmallButton(waiting ? "click in the view..." : key)) {
            if (waiting) pick.escape();
            else pick.startReplacing(pair, side);
        }
        ImGui::PopID();
        buttons[key] = boxJson(lastItemBox());
    }
    if (ImGui::InputScalarN("patient (mm)", ImGuiDataType_Double, &typed.fixed.x, 3, nullptr, nullptr, "%.2f", flags) &&
        typed.fixed != pair.fixed)
        context.execute(std::make_unique<EditLandmark>(PlanEdit::Move, typed));
    typed = pair;
    if (ImGui::InputScalarN("mesh (own mm)", ImGuiDataType_Double, &typed.moving.x, 3, nullptr, nullptr, "%.2f", flags) &&
        typed.moving != pair.moving)
        context.execute(std::make_unique<EditLandmark>(PlanEdit::Move, typed));
    if (remove) context.execute(std::make_unique<EditLandmark>(PlanEdit::Remove, pair));
    ImGui::PopID();
}

}  // namespace

void LandmarkPanel::draw(ViewerContext& context, PickMode& pick) {
    shown_ = false;
    const Scene& scene = context.document.scene();
    if (scene.meshes.empty()) return;
    if (!ImGui::CollapsingHeader("Landmarks", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const Mesh* mesh = findMesh(scene, context.selectedMesh);
    if (!mesh) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("select a mesh under Meshes to register it");
        ImGui::PopTextWrapPos();
        return;
    }
    shown_ = true;
    ImGui::PushID("landmarks");
    const bool picking = pick.tool() == PickTool::Landmark;
    if (ImGui::Button(picking ? "Stop picking (Esc)" : "Pick landmarks (L)")) {
        if (picking) pick.stop();
        else pick.start(PickTool::Landmark, mesh->id);
    }
    pickButton_ = lastItemBox();
    ImGui::SameLine();
    if (ImGui::Button("Add a pair to type")) context.execute(typedLandmarkCommand(scene, mesh->id));
    if (picking) ImGui::TextWrapped("%s", pick.prompt(scene).c_str());
    int kind = int(kind_);
    ImGui::RadioButton("rigid", &kind, int(RegistrationKind::Rigid));
    ImGui::SameLine();
    ImGui::RadioButton("similarity (with scale)", &kind, int(RegistrationKind::Similarity));
    kind_ = RegistrationKind(kind);

    const LandmarkRegistrationView view = landmarkRegistrationView(scene, mesh->id, kind_);
    rowButtons_ = nlohmann::json::object();
    for (size_t i = 0; i < view.rows.size(); ++i)
        pairRow(context, pick, view.rows[i], i + 1, rowButtons_[view.rows[i].pair.name]);
    if (view.fit) {
        ImGui::Text("FRE %.3f mm", view.fit->result.fre);
        ImGui::Text("expected TRE at the mesh centre %.3f mm", view.fit->treAtMeshCentre);
        if (kind_ == RegistrationKind::Similarity) ImGui::TextDisabled("scale %.5f", view.fit->result.scale);
    }
    ImGui::BeginDisabled(!view.fit || view.registered);
    if (ImGui::Button("Register")) {
        std::string refusal;
        if (auto command = registrationCommand(context.document.scene(), mesh->id, kind_, refusal))
            context.execute(std::move(command));
    }
    ImGui::EndDisabled();
    registerButton_ = lastItemBox();
    if (!view.refusal.empty()) {
        ImGui::SameLine();
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(kRefusalColour, "%s", view.refusal.c_str());
        ImGui::PopTextWrapPos();
    } else if (view.registered) {
        ImGui::SameLine();
        ImGui::TextDisabled("the mesh is at the fit");
    }
    ImGui::PopID();
}

nlohmann::json LandmarkPanel::state(const ViewerContext& context, double pixelsPerUnit) const {
    nlohmann::json state;
    state["shown"] = shown_;
    state["kind"] = kind_ == RegistrationKind::Rigid ? "rigid" : "similarity";
    auto box = [&](const ImVec4& b) {
        return nlohmann::json::array({b.x * pixelsPerUnit, b.y * pixelsPerUnit, b.z * pixelsPerUnit, b.w * pixelsPerUnit});
    };
    state["pick_button"] = box(pickButton_);
    state["register_button"] = box(registerButton_);
    // Each pair's buttons that pick its patient side and its mesh side again.
    state["pick_again_buttons"] = nlohmann::json::object();
    for (const auto& [name, buttons] : rowButtons_.items())
        for (const auto& [side, b] : buttons.items())
            state["pick_again_buttons"][name][side] =
                box(ImVec4(b[0].get<float>(), b[1].get<float>(), b[2].get<float>(), b[3].get<float>()));
    const LandmarkRegistrationView view = landmarkRegistrationView(context.document.scene(), context.selectedMesh, kind_);
    state["refusal"] = view.refusal;
    state["registered"] = view.registered;
    if (view.fit) {
        state["fre"] = view.fit->result.fre;
        state["tre_at_centre"] = view.fit->treAtMeshCentre;
        state["residuals"] = view.fit->result.residuals;
    }
    return state;
}

}  // namespace dovetail
