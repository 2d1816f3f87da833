#pragma once
#include <string>
#include <vector>

namespace dovetail {
// `dovetail view SCENE.json [--screenshot OUT.png --frames N]`; returns the exit code.
int runViewer(const std::vector<std::string>& arguments);
}  // namespace dovetail
