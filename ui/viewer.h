#pragma once
#include <string>
#include <vector>

namespace dovetail {
extern const char* const kViewUsage;
// `dovetail view SCENE.json [options]` (kViewUsage); returns the exit code.
int runViewer(const std::vector<std::string>& arguments);
}  // namespace dovetail
