#pragma once
#include <string>
#include <vector>

namespace dovetail {
extern const char* const kViewUsage;
// `dovetail view SCENE.json [--screenshot OUT.png --frames N] [--verbose]`; returns the exit code.
int runViewCommand(const std::vector<std::string>& arguments);
}  // namespace dovetail
