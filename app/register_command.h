#pragma once
#include <string>
#include <vector>

namespace dovetail {
// `dovetail register --fixed F.json --moving M.json [--similarity] [--target x,y,z] [--json]`:
// the landmark fit of the moving points onto the fixed ones, its FRE, residuals and expected TRE.
int runRegisterCommand(const std::vector<std::string>& arguments);
extern const char* const kRegisterUsage;
}  // namespace dovetail
