#pragma once
// Single scene values in their scene-file JSON form, both ways
// (docs/scene-format.md). The scene reader, the plan writer and the edit
// commands' JSON forms (edit/) all go through these, so a value reads and
// writes the same everywhere and what a writer gives reads back to the same
// bits. Readers throw InputError naming the file and the JSON path.
#include <nlohmann/json.hpp>

#include "io/json_fields.h"
#include "scene/scene.h"

namespace dovetail {

// Defined in scene_file.cpp, with the rest of the scene reader.
glm::dmat4 readTransform(const JsonFields& node);
TransferFunction readTransferFunction(const JsonFields& node);
Camera readCamera(const JsonFields& node);
// The keys given replace those of `base`; the others keep its values.
RenderSettings readRenderSettings(const JsonFields& node, const RenderSettings& base);

// [r, g, b, a], each from 0 to 1.
glm::vec4 readColor(const JsonFields& node);
// A finite number of at least 0.
double readOpacityScale(const JsonFields& node);
// {"enabled": true, "ambient": 0.3, "diffuse": 0.6, "specular": 0.3, "shininess": 20}:
// the keys given replace those of `base`; "enabled" left out is true (an
// object given turns shading on). Terms from 0 to 10, shininess from 1 to 1000.
VolumeShading readVolumeShading(const JsonFields& node, const VolumeShading& base);

// 16 numbers, row-major.
nlohmann::json transformJson(const glm::dmat4& transform);
// Each channel as the shortest decimal that reads back to the same float.
nlohmann::json colorJson(const glm::vec4& color);
nlohmann::json vectorJson(const glm::dvec3& vector);
nlohmann::json transferFunctionJson(const TransferFunction& function);
// Every field, `projection` included (both fov_deg and ortho_height are kept).
nlohmann::json cameraJson(const Camera& camera);
// Every key, "enabled" included.
nlohmann::json volumeShadingJson(const VolumeShading& shading);
// Every key of `render`.
nlohmann::json renderSettingsJson(const RenderSettings& settings);

}  // namespace dovetail
