#pragma once
#include <string>

namespace dovetail {

// Writes `bytes` to `path` whole or not at all: to a hidden temporary in the
// same folder, then renamed over the target (atomic on one file system).
// Throws InputError naming the path and `what` ("image", "mesh", ...).
void writeWholeFile(const std::string& path, const std::string& bytes, const std::string& what = "file");

}  // namespace dovetail
