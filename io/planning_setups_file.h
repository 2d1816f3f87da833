#pragma once
// The planning tools' set-ups in a scene file or plan (docs/scene-format.md,
// "clearances" and "scalpel_paths"), both ways. Objects by name, as every
// JSON form of Dovetail names them; read after the scene's objects and ids.
#include <vector>

#include <nlohmann/json.hpp>

#include "io/json_fields.h"
#include "scene/scene.h"

namespace dovetail {

// Reads root's "clearances" and "scalpel_paths" into `scene` (whose volumes
// and meshes are read). Errors through JsonFields::fail, naming the JSON path.
void readPlanningSetups(const JsonFields& root, Scene& scene);
// Adds them to a plan's root object (nothing when the scene has none), keys in order.
void writePlanningSetups(const Scene& scene, nlohmann::ordered_json& root);

// A "clearances" list, both ways (its objects, by name, must be in `scene`;
// clearancesJson expects every id to name one).
std::vector<ClearanceSetup> readClearances(const JsonFields& list, const Scene& scene);
nlohmann::ordered_json clearancesJson(const Scene& scene, const std::vector<ClearanceSetup>& setups);

// The JSON form of a path's depth edit, and its check (a finite depth from 0
// to the path's length); edit/ reads and writes it through these.
double readScalpelDepth(const JsonFields& node, const ScalpelPath& path);

// One path's keys less "mesh" (read into a path of `mesh`), as scalpel_paths[i]
// holds them; the path edit (edit/scalpel_path_command.h) reads and writes them.
ScalpelPath readScalpelPath(const JsonFields& node, const Scene& scene, ObjectId mesh);
nlohmann::ordered_json scalpelPathJson(const Scene& scene, const ScalpelPath& path);
// A "scalpel_paths" list (each path with its "mesh"; one path a mesh), both ways.
std::vector<ScalpelPath> readScalpelPaths(const JsonFields& list, const Scene& scene);
nlohmann::ordered_json scalpelPathsJson(const Scene& scene, const std::vector<ScalpelPath>& paths);

}  // namespace dovetail
