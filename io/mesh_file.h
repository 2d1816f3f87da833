#pragma once
#include <string>

#include "scene/mesh.h"

namespace dovetail {

// STL (ASCII and binary, stl_file.h); OBJ, PLY and OFF (text_mesh_files.cpp);
// glTF and GLB (gltf_file.h). Positions are
// multiplied by `unitScale` (1000 for metres). Throws InputError.
Mesh readMeshFile(const std::string& path, double unitScale);

// By the extension in any case (file_names.h).
bool isMeshFileName(const std::string& path);
// The scale to mm of a file whose unit the scene does not give: 1000 for glTF
// (its specification is in metres), 1 for the others (mm).
double defaultUnitScale(const std::string& path);

}  // namespace dovetail
