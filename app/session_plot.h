#pragma once
// `dovetail replay --plot`: bench/plot_session.py draws the per-frame CSV
// with matplotlib. Found before any frame is rendered, so a missing
// interpreter or library is a usage error (exit 2), not a failure at the end.
#include <string>

namespace dovetail {

struct SessionPlotTool {
    std::string python;  // an interpreter that imports matplotlib
    std::string script;  // plot_session.py
};

// The interpreter: $DOVETAIL_PYTHON when set, else python3 from PATH, else
// the system's /usr/bin/python3. The script: next to the executable, else in
// the source tree the executable was built from. Throws UsageError.
SessionPlotTool findSessionPlotTool();

// Draws `csv` into `image` (a temporary renamed into place). Throws
// std::runtime_error when the script fails.
void plotSession(const SessionPlotTool& tool, const std::string& csv, const std::string& image,
                 const std::string& title);

}  // namespace dovetail
