#pragma once
// A small scene for the edit tests: two procedural volumes and two meshes,
// read from scene-file text so that every object has its source and an id
// (volumes 1 and 2, meshes 3 and 4).
#include "io/scene_file.h"
#include "scene/scene.h"

namespace dovetail::testing {

inline Scene editTestScene() {
    return parseSceneText(R"({
      "volumes": [
        {"name": "ct", "procedural": {"kind": "box", "dims": [4, 4, 4]},
         "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]]}},
        {"name": "mr", "procedural": {"kind": "sphere", "dims": [4, 4, 4]},
         "transfer_function": {"points": [[0, 0, 0, 0, 0]]}}
      ],
      "meshes": [
        {"name": "plate", "procedural": {"kind": "box", "size": [4, 3, 1]}, "color": [1, 0.5, 0.25, 0.5]},
        {"name": "screw", "triangles": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "lit": false}
      ],
      "camera": {"eye": [0, 0, 50], "center": [0, 0, 0]}
    })", "scene.json", ".");
}

constexpr ObjectId kCt = 1, kMr = 2, kPlate = 3, kScrew = 4;

}  // namespace dovetail::testing
