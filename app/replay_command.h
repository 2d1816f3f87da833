#pragma once
#include <string>
#include <vector>

namespace dovetail {
// `dovetail replay SESSION.jsonl -o DIR [...]`; returns the exit code.
int runReplayCommand(const std::vector<std::string>& arguments);
extern const char* const kReplayUsage;
}  // namespace dovetail
