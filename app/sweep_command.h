#pragma once
#include <string>
#include <vector>

namespace dovetail {
// `dovetail sweep SCENE [--slices ...] [--csv OUT.csv] [...]`: frame time
// against error over combinations of settings; returns the exit code.
int runSweepCommand(const std::vector<std::string>& arguments);
extern const char* const kSweepUsage;
}  // namespace dovetail
