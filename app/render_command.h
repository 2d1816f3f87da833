#pragma once
#include <string>
#include <vector>

namespace dovetail {
// `dovetail render SCENE -o out.png [...]`; returns the exit code.
int runRenderCommand(const std::vector<std::string>& arguments);
extern const char* const kRenderUsage;
}  // namespace dovetail
