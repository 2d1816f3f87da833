#pragma once
#include <string>

namespace dovetail {

// Writes `bytes` to `path` whole or not at all: to a hidden temporary in the
// same folder, then renamed over the target (atomic on one file system).
// Throws InputError naming the path and `what` ("image", "mesh", ...).
void writeWholeFile(const std::string& path, const std::string& bytes, const std::string& what = "file");

// Why `path` cannot be written (it is a folder; its folder is missing, not a
// folder, or refuses a new file); empty when it can. For checking outputs
// before the work that produces them.
std::string unwritablePathReason(const std::string& path);

}  // namespace dovetail
