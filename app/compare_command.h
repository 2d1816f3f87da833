#pragma once
#include <string>
#include <vector>

namespace dovetail {
// `dovetail compare A B [--heatmap err.png] [--json]`; returns the exit code.
int runCompareCommand(const std::vector<std::string>& arguments);
extern const char* const kCompareUsage;
}  // namespace dovetail
