#pragma once
#include <string>
#include <vector>

namespace dovetail {
// `dovetail plan-check PLAN.json [--json]`: a saved plan's planning figures, section by section.
int runPlanCheckCommand(const std::vector<std::string>& arguments);
extern const char* const kPlanCheckUsage;
}  // namespace dovetail
