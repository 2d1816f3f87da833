#pragma once
#include <string>

#include "scene/mesh.h"

namespace dovetail {

// glTF 2.0 (.gltf with its buffers, or .glb) through tinygltf: every triangle
// primitive of every mesh reached from the default scene's nodes, with the node
// transforms applied. Positions are multiplied by `unitScale` (glTF is in
// metres, so the scene's default for it is 1000). Throws InputError.
Mesh readGltfFile(const std::string& path, double unitScale);

}  // namespace dovetail
