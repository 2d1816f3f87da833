#pragma once
#include <string>
#include <vector>

namespace dovetail {
// `dovetail info PATH [--series UID|INDEX]`: what a volume or mesh file holds, as JSON.
int runInfoCommand(const std::vector<std::string>& arguments);
extern const char* const kInfoUsage;
}  // namespace dovetail
