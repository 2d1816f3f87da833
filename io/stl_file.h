#pragma once
#include <string>

#include "scene/mesh.h"

namespace dovetail {

// STL, ASCII or binary (told apart by the size a binary header implies). Read
// here rather than through OpenMesh so that every triangle is kept as written
// (OpenMesh merges vertices and drops faces it cannot merge, NaN ones
// included) and an error can name the triangle. Throws InputError.
Mesh readStlFile(const std::string& path, double unitScale);

// Writes binary STL (positions only), whole or not at all (whole_file.h).
// Throws InputError.
void writeStlFile(const Mesh& mesh, const std::string& path);

}  // namespace dovetail
