#pragma once
// The plots of `dovetail replay --plot` and `dovetail sweep --plot`: a
// matplotlib script from bench/ run on the command's CSV. Found before any
// work is done, so a missing interpreter or library is a usage error (exit 2),
// not a failure after minutes of rendering.
#include <string>

namespace dovetail {

struct PlotScript {
    std::string python;  // an interpreter that imports matplotlib
    std::string script;  // the script's path
};

// The interpreter: $DOVETAIL_PYTHON when set, else python3 from PATH, else
// Debian's system python3 (where python3-matplotlib installs; a pyenv or
// virtual environment first in PATH does not see it). The script (e.g.
// "plot_sweep.py"): next to the executable, else in the source tree's bench/.
// Throws UsageError saying what is missing.
PlotScript findPlotScript(const std::string& scriptName);

// Runs the script as `script CSV IMAGE --title TITLE`; the image is written to
// a temporary beside `image` and renamed over it, so a failed plot leaves no
// half-written PNG. Throws std::runtime_error when the script fails.
void runPlotScript(const PlotScript& plot, const std::string& csv, const std::string& image,
                   const std::string& title);

}  // namespace dovetail
