#pragma once
// The clearance and scalpel-path sections of `dovetail plan-check`, and the
// output of `dovetail clearance`: text for people, JSON for scripts.
#include <string>

#include <nlohmann/json.hpp>

#include "planning/clearance_report.h"

namespace dovetail {

std::string clearanceReportText(const ClearanceReport& report);
nlohmann::json clearanceReportJson(const ClearanceReport& report);
std::string pathReportText(const PathReport& report);
nlohmann::json pathReportJson(const PathReport& report);

}  // namespace dovetail
