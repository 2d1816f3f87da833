#pragma once
// Landmark pairs and measurements (scene/plan_objects.h) in their JSON form,
// both ways: the plan file's "landmarks" and "measurements" lists and the
// edit commands' events use the same (docs/scene-format.md). Meshes are named
// by name. Readers throw InputError naming the file and the JSON path.
#include <string>

#include <nlohmann/json.hpp>

#include "io/json_fields.h"
#include "scene/scene.h"

namespace dovetail {

// {"mesh": NAME, "fixed": [x, y, z], "moving": [x, y, z]} (no name).
nlohmann::json landmarkJson(const Scene& scene, const LandmarkPair& pair);
// The mesh must be one mesh of `scene` by that name.
LandmarkPair readLandmark(const JsonFields& node, const Scene& scene, const std::string& name);

// {"points": [[x, y, z], [x, y, z]]} (an angle: three points) (no name).
nlohmann::json measurementJson(const Measurement& measurement);
Measurement readMeasurement(const JsonFields& node, const std::string& name);
// 2 or 3 points.
std::vector<glm::dvec3> readMeasurementPoints(const JsonFields& points);

// A point a plan can hold: finite and within the world's float range.
void readPlanPoint(const JsonFields& node, glm::dvec3& point);

// A "landmarks" or "measurements" list ({"name": ..., and the form above}),
// names unique in the list, both ways: the plan's lists, and the events that
// set a list whole (edit/plan_list_commands.h).
std::vector<LandmarkPair> readLandmarks(const JsonFields& list, const Scene& scene);
nlohmann::ordered_json landmarksJson(const Scene& scene, const std::vector<LandmarkPair>& pairs);
std::vector<Measurement> readMeasurements(const JsonFields& list);
nlohmann::ordered_json measurementsJson(const std::vector<Measurement>& measurements);

// The file's optional "landmarks" and "measurements" lists ({"name": ..., and
// the form above}), names unique in each list, into scene.plan.
void readPlanObjects(const JsonFields& root, Scene& scene);
// Adds those lists to `root` when not empty.
void writePlanObjects(const Scene& scene, nlohmann::ordered_json& root);

}  // namespace dovetail
