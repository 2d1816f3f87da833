#pragma once
#include <string>

#include "scene/scene.h"

namespace dovetail {

// Reads a scene JSON file (docs/scene-format.md). Relative file names inside it
// are taken from the scene file's folder. Throws InputError naming the JSON path.
// The readers' warnings are kept in Scene::warnings ("volumes[0] (ct): ...").
Scene loadSceneFile(const std::string& path);

// The same from text; `label` names the source in errors.
Scene parseSceneText(const std::string& text, const std::string& label,
                     const std::string& baseDirectory);

}  // namespace dovetail
