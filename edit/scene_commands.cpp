#include "edit/scene_commands.h"

#include "edit/clearance_setups_command.h"
#include "edit/plan_list_commands.h"
#include "edit/scalpel_blade_command.h"
#include "edit/scalpel_depth_command.h"
#include "edit/scalpel_path_command.h"
#include "io/scene_values.h"

namespace dovetail {
namespace {

std::string quoted(const std::string& name) { return "'" + name + "'"; }

}  // namespace

std::string MeshPoseProperty::name(const std::string& object, const Value&) { return "Move " + quoted(object); }
nlohmann::json MeshPoseProperty::toJson(const Value& value) { return {{"transform", transformJson(value)}}; }
MeshPoseProperty::Value MeshPoseProperty::fromJson(const JsonFields& event, const Value&) {
    return readTransform(event.child("transform"));
}

std::string MeshAppearanceProperty::name(const std::string& object, const Value&) {
    return "Appearance of " + quoted(object);
}
nlohmann::json MeshAppearanceProperty::toJson(const Value& value) {
    return {{"color", colorJson(value.color)}, {"lit", value.lit}};
}
MeshAppearanceProperty::Value MeshAppearanceProperty::fromJson(const JsonFields& event, const Value& current) {
    Value value = current;
    if (event.has("color")) value.color = readColor(event.child("color"));
    if (event.has("lit")) value.lit = event.child("lit").boolean();
    return value;
}

std::string MeshVisibilityProperty::name(const std::string& object, const Value& visible) {
    return (visible ? "Show " : "Hide ") + quoted(object);
}
nlohmann::json MeshVisibilityProperty::toJson(const Value& value) { return {{"visible", value}}; }
MeshVisibilityProperty::Value MeshVisibilityProperty::fromJson(const JsonFields& event, const Value&) {
    return event.child("visible").boolean();
}

std::string VolumeTransferFunctionProperty::name(const std::string& object, const Value&) {
    return "Transfer function of " + quoted(object);
}
nlohmann::json VolumeTransferFunctionProperty::toJson(const Value& value) {
    return {{"transfer_function", transferFunctionJson(value)}};
}
VolumeTransferFunctionProperty::Value VolumeTransferFunctionProperty::fromJson(const JsonFields& event,
                                                                               const Value&) {
    return readTransferFunction(event.child("transfer_function"));
}

std::string VolumeVisibilityProperty::name(const std::string& object, const Value& visible) {
    return (visible ? "Show " : "Hide ") + quoted(object);
}
nlohmann::json VolumeVisibilityProperty::toJson(const Value& value) { return {{"visible", value}}; }
VolumeVisibilityProperty::Value VolumeVisibilityProperty::fromJson(const JsonFields& event, const Value&) {
    return event.child("visible").boolean();
}

std::string VolumeOpacityScaleProperty::name(const std::string& object, const Value&) {
    return "Opacity of " + quoted(object);
}
nlohmann::json VolumeOpacityScaleProperty::toJson(const Value& value) { return {{"opacity_scale", value}}; }
VolumeOpacityScaleProperty::Value VolumeOpacityScaleProperty::fromJson(const JsonFields& event, const Value&) {
    return readOpacityScale(event.child("opacity_scale"));
}

std::string VolumeShadingProperty::name(const std::string& object, const Value& value) {
    return (value.enabled ? "Shading of " : "Shading off for ") + quoted(object);
}
nlohmann::json VolumeShadingProperty::toJson(const Value& value) { return {{"shading", volumeShadingJson(value)}}; }
VolumeShadingProperty::Value VolumeShadingProperty::fromJson(const JsonFields& event, const Value& current) {
    return readVolumeShading(event.child("shading"), current);
}

std::string RenderSettingsProperty::name(const std::string&, const Value&) { return "Render settings"; }
nlohmann::json RenderSettingsProperty::toJson(const Value& value) { return {{"render", renderSettingsJson(value)}}; }
RenderSettingsProperty::Value RenderSettingsProperty::fromJson(const JsonFields& event, const Value& current) {
    return readRenderSettings(event.child("render"), current);
}

std::string CameraProperty::name(const std::string&, const Value&) { return "Camera"; }
nlohmann::json CameraProperty::toJson(const Value& value) { return {{"camera", cameraJson(value)}}; }
CameraProperty::Value CameraProperty::fromJson(const JsonFields& event, const Value&) {
    return readCamera(event.child("camera"));
}

template class SetProperty<MeshPoseProperty>;
template class SetProperty<MeshAppearanceProperty>;
template class SetProperty<MeshVisibilityProperty>;
template class SetProperty<VolumeTransferFunctionProperty>;
template class SetProperty<VolumeVisibilityProperty>;
template class SetProperty<VolumeOpacityScaleProperty>;
template class SetProperty<VolumeShadingProperty>;
template class SetProperty<RenderSettingsProperty>;
template class SetProperty<CameraProperty>;

void addSceneCommands(CommandRegistry& registry) {
    addPropertyCommand<MeshPoseProperty>(registry);
    addPropertyCommand<MeshAppearanceProperty>(registry);
    addPropertyCommand<MeshVisibilityProperty>(registry);
    addPropertyCommand<VolumeTransferFunctionProperty>(registry);
    addPropertyCommand<VolumeVisibilityProperty>(registry);
    addPropertyCommand<VolumeOpacityScaleProperty>(registry);
    addPropertyCommand<VolumeShadingProperty>(registry);
    addPropertyCommand<RenderSettingsProperty>(registry);
    addPropertyCommand<CameraProperty>(registry);
    addScalpelDepthCommand(registry);
    addScalpelPathCommand(registry);
    addScalpelBladeCommand(registry);
    addClearancesCommand(registry);
    addPlanListCommands(registry);
}

std::vector<std::unique_ptr<Command>> currentStateCommands(const Scene& scene) {
    std::vector<std::unique_ptr<Command>> commands;
    commands.push_back(std::make_unique<SetRenderSettings>(scene.render));
    commands.push_back(std::make_unique<SetCamera>(scene.camera));
    for (const Volume& volume : scene.volumes) {
        commands.push_back(std::make_unique<SetVolumeTransferFunction>(volume.id, volume.transfer));
        commands.push_back(std::make_unique<SetVolumeOpacityScale>(volume.id, volume.opacityScale));
        commands.push_back(std::make_unique<SetVolumeVisibility>(volume.id, volume.visible));
        commands.push_back(std::make_unique<SetVolumeShading>(volume.id, volume.shading));
    }
    for (const Mesh& mesh : scene.meshes) {
        commands.push_back(std::make_unique<SetMeshPose>(mesh.id, mesh.transform));
        commands.push_back(std::make_unique<SetMeshAppearance>(mesh.id, MeshAppearance{mesh.color, mesh.lit}));
        commands.push_back(std::make_unique<SetMeshVisibility>(mesh.id, mesh.visible));
    }
    // The planning tools' lists, whole: a plan opened and edited before
    // recording holds others than its file (a path removed, a pair added).
    commands.push_back(std::make_unique<SetClearances>(scene.clearances));
    commands.push_back(std::make_unique<SetScalpelPaths>(scene.scalpelPaths));
    commands.push_back(std::make_unique<SetLandmarks>(scene.plan.landmarks));
    commands.push_back(std::make_unique<SetMeasurements>(scene.plan.measurements));
    return commands;
}

}  // namespace dovetail
