#pragma once
#include <memory>
#include <vector>
// The workstation's edits of the scene, each a SetProperty (property_command.h),
// with their JSON forms (a session file's events, less their "t"):
//
//   SetMeshPose               {"mesh": "NAME", "transform": [16 numbers, row-major]}
//   SetMeshAppearance         {"mesh": "NAME", "color": [r, g, b, a], "lit": true}  (either key alone too)
//   SetMeshVisibility         {"mesh": "NAME", "visible": false}
//   SetVolumeTransferFunction {"volume": "NAME", "transfer_function": {"points": [...], "unit_distance": 1}}
//   SetVolumeVisibility       {"volume": "NAME", "visible": true}
//   SetVolumeOpacityScale     {"volume": "NAME", "opacity_scale": 0.5}
//   SetVolumeShading          {"volume": "NAME", "shading": {"enabled": true, "ambient": 0.3, ...}}
//   SetRenderSettings         {"render": {"slices": 128, ...}}  (keys left out keep their values)
//   SetCamera                 {"camera": {"eye": [..], "center": [..], "up": [..], "projection": ...,
//                                        "fov_deg": 30, "ortho_height": 100}}  (not an undo step by default)
//
// Values are written as the scene file writes them (io/scene_values.h).
#include <string>
#include <vector>

#include "edit/property_command.h"

namespace dovetail {

struct MeshAppearance {
    glm::vec4 color{1.0f};  // not premultiplied; a < 1 is translucent
    bool lit = true;
    bool operator==(const MeshAppearance&) const = default;
};

struct MeshPoseProperty {
    using Object = Mesh;
    using Value = glm::dmat4;
    static constexpr const char* kKind = "mesh pose";
    static constexpr Change kChange = Change::Placement;
    static constexpr bool kUndoStep = true;
    static std::vector<std::string> keys() { return {"transform"}; }
    static Value get(const Mesh& mesh) { return mesh.transform; }
    static void set(Mesh& mesh, const Value& value) { mesh.transform = value; }
    static std::string name(const std::string& object, const Value&);
    static nlohmann::json toJson(const Value& value);
    static Value fromJson(const JsonFields& event, const Value& current);
};

struct MeshAppearanceProperty {
    using Object = Mesh;
    using Value = MeshAppearance;
    static constexpr const char* kKind = "mesh appearance";
    static constexpr Change kChange = Change::Appearance;
    static constexpr bool kUndoStep = true;
    static std::vector<std::string> keys() { return {"color", "lit"}; }
    static Value get(const Mesh& mesh) { return {mesh.color, mesh.lit}; }
    static void set(Mesh& mesh, const Value& value) {
        mesh.color = value.color;
        mesh.lit = value.lit;
    }
    static std::string name(const std::string& object, const Value&);
    static nlohmann::json toJson(const Value& value);
    static Value fromJson(const JsonFields& event, const Value& current);
};

struct MeshVisibilityProperty {
    using Object = Mesh;
    using Value = bool;
    static constexpr const char* kKind = "mesh visibility";
    static constexpr Change kChange = Change::Visibility;
    static constexpr bool kUndoStep = true;
    static std::vector<std::string> keys() { return {"visible"}; }
    static Value get(const Mesh& mesh) { return mesh.visible; }
    static void set(Mesh& mesh, const Value& value) { mesh.visible = value; }
    static std::string name(const std::string& object, const Value& visible);
    static nlohmann::json toJson(const Value& value);
    static Value fromJson(const JsonFields& event, const Value& current);
};

struct VolumeTransferFunctionProperty {
    using Object = Volume;
    using Value = TransferFunction;
    static constexpr const char* kKind = "volume transfer function";
    static constexpr Change kChange = Change::TransferFunction;
    static constexpr bool kUndoStep = true;
    static std::vector<std::string> keys() { return {"transfer_function"}; }
    static Value get(const Volume& volume) { return volume.transfer; }
    static void set(Volume& volume, const Value& value) { volume.transfer = value; }
    static std::string name(const std::string& object, const Value&);
    static nlohmann::json toJson(const Value& value);
    static Value fromJson(const JsonFields& event, const Value& current);
};

struct VolumeVisibilityProperty {
    using Object = Volume;
    using Value = bool;
    static constexpr const char* kKind = "volume visibility";
    static constexpr Change kChange = Change::Visibility;
    static constexpr bool kUndoStep = true;
    static std::vector<std::string> keys() { return {"visible"}; }
    static Value get(const Volume& volume) { return volume.visible; }
    static void set(Volume& volume, const Value& value) { volume.visible = value; }
    static std::string name(const std::string& object, const Value& visible);
    static nlohmann::json toJson(const Value& value);
    static Value fromJson(const JsonFields& event, const Value& current);
};

struct VolumeOpacityScaleProperty {
    using Object = Volume;
    using Value = double;
    static constexpr const char* kKind = "volume opacity scale";
    static constexpr Change kChange = Change::Appearance;
    static constexpr bool kUndoStep = true;
    static std::vector<std::string> keys() { return {"opacity_scale"}; }
    static Value get(const Volume& volume) { return volume.opacityScale; }
    static void set(Volume& volume, const Value& value) { volume.opacityScale = value; }
    static std::string name(const std::string& object, const Value&);
    static nlohmann::json toJson(const Value& value);
    static Value fromJson(const JsonFields& event, const Value& current);
};

struct VolumeShadingProperty {
    using Object = Volume;
    using Value = VolumeShading;
    static constexpr const char* kKind = "volume shading";
    static constexpr Change kChange = Change::Shading;
    static constexpr bool kUndoStep = true;
    static std::vector<std::string> keys() { return {"shading"}; }
    static Value get(const Volume& volume) { return volume.shading; }
    static void set(Volume& volume, const Value& value) { volume.shading = value; }
    static std::string name(const std::string& object, const Value&);
    static nlohmann::json toJson(const Value& value);
    static Value fromJson(const JsonFields& event, const Value& current);
};

struct RenderSettingsProperty {
    using Object = Scene;
    using Value = RenderSettings;
    static constexpr const char* kKind = "render settings";
    static void report(ChangeReport& report) { report.addRenderSettings(); }
    static constexpr bool kUndoStep = true;
    static std::vector<std::string> keys() { return {"render"}; }
    static Value get(const Scene& scene) { return scene.render; }
    static void set(Scene& scene, const Value& value) { scene.render = value; }
    static std::string name(const std::string&, const Value&);
    static nlohmann::json toJson(const Value& value);
    static Value fromJson(const JsonFields& event, const Value& current);
};

struct CameraProperty {
    using Object = Scene;
    using Value = Camera;
    static constexpr const char* kKind = "camera";
    static void report(ChangeReport& report) { report.addCamera(); }
    // A view is not an edit of the plan: undo leaves it (setUndoStep(true) to undo one).
    static constexpr bool kUndoStep = false;
    static std::vector<std::string> keys() { return {"camera"}; }
    static Value get(const Scene& scene) { return scene.camera; }
    static void set(Scene& scene, const Value& value) { scene.camera = value; }
    static std::string name(const std::string&, const Value&);
    static nlohmann::json toJson(const Value& value);
    static Value fromJson(const JsonFields& event, const Value& current);
};

using SetMeshPose = SetProperty<MeshPoseProperty>;
using SetMeshAppearance = SetProperty<MeshAppearanceProperty>;
using SetMeshVisibility = SetProperty<MeshVisibilityProperty>;
using SetVolumeTransferFunction = SetProperty<VolumeTransferFunctionProperty>;
using SetVolumeVisibility = SetProperty<VolumeVisibilityProperty>;
using SetVolumeOpacityScale = SetProperty<VolumeOpacityScaleProperty>;
using SetVolumeShading = SetProperty<VolumeShadingProperty>;
using SetRenderSettings = SetProperty<RenderSettingsProperty>;
using SetCamera = SetProperty<CameraProperty>;

extern template class SetProperty<MeshPoseProperty>;
extern template class SetProperty<MeshAppearanceProperty>;
extern template class SetProperty<MeshVisibilityProperty>;
extern template class SetProperty<VolumeTransferFunctionProperty>;
extern template class SetProperty<VolumeVisibilityProperty>;
extern template class SetProperty<VolumeOpacityScaleProperty>;
extern template class SetProperty<RenderSettingsProperty>;
extern template class SetProperty<CameraProperty>;

// Registers every command above (CommandRegistry::standard holds them).
void addSceneCommands(CommandRegistry& registry);

// Commands that set every recordable property of `scene` to its current
// value, and its clearances, scalpel paths, landmarks and measurements whole
// (plan_list_commands.h): a recording's starting state, a replay's reset.
std::vector<std::unique_ptr<Command>> currentStateCommands(const Scene& scene);

}  // namespace dovetail
