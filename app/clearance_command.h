#pragma once
#include <string>
#include <vector>

namespace dovetail {
// `dovetail clearance SCENE --mesh NAME (--volume NAME --threshold T | --to-mesh NAME) [--bands R,A] [--json]`;
// returns the exit code.
int runClearanceCommand(const std::vector<std::string>& arguments);
extern const char* const kClearanceUsage;
}  // namespace dovetail
