#pragma once
#include <string>

#include "scene/mesh.h"

namespace dovetail {

// STL (ASCII and binary, stl_file.h); OBJ, PLY and OFF (text_mesh_files.cpp);
// glTF and GLB (gltf_file.h). Positions are
// multiplied by `unitScale` (1000 for metres). Throws InputError.
Mesh readMeshFile(const std::string& path, double unitScale);

// A file's extension in lower case (".stl" for "PLATE.STL"): the reader and
// the default unit go by it, whatever the case the file name is written in.
std::string lowerCaseExtension(const std::string& path);
bool isMeshFileName(const std::string& path);
// The scale to mm of a file whose unit the scene does not give: 1000 for glTF
// (its specification is in metres), 1 for the others (mm).
double defaultUnitScale(const std::string& path);

}  // namespace dovetail
