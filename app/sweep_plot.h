#pragma once
// `dovetail sweep --plot`: bench/plot_sweep.py draws the CSV with matplotlib.
// Found before any work is done, so a missing interpreter or library is a
// usage error (exit 2), not a failure after minutes of rendering.
#include <string>

namespace dovetail {

struct PlotTool {
    std::string python;  // an interpreter that imports matplotlib
    std::string script;  // plot_sweep.py
};

// The interpreter: $DOVETAIL_PYTHON when set, else python3 from PATH, else
// Debian's system python3 (where python3-matplotlib installs; a pyenv or
// virtual environment first in PATH does not see it). The script: next to
// the executable, else in the source tree the executable was built from.
// Throws UsageError saying what is missing.
PlotTool findPlotTool();

// Runs the script on the CSV; the image is written to a temporary beside
// `image` and renamed over it, so a failed plot leaves no half-written PNG.
// Throws std::runtime_error when the script fails.
void runPlot(const PlotTool& tool, const std::string& csv, const std::string& image, const std::string& title);

}  // namespace dovetail
