#pragma once
#include <string>

#include "scene/mesh.h"

namespace dovetail {

// STL (ASCII and binary, stl_file.h); OBJ, PLY and OFF (text_mesh_files.cpp);
// glTF and GLB (gltf_file.h). Positions are
// multiplied by `unitScale` (1000 for metres). Throws InputError.
Mesh readMeshFile(const std::string& path, double unitScale);

}  // namespace dovetail
