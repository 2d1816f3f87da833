#include "app/compare_command.h"

#include <cstdio>
#include <iostream>

#include "app/command_line.h"
#include "io/image_file.h"
#include "io/input_error.h"
#include "render/error_metrics.h"

namespace dovetail {

const char* const kCompareUsage =
    "dovetail compare A.pfm|png B.pfm|png [--heatmap ERR.png] [--json]\n"
    "  RMSE, max absolute error, PSNR and the share of pixels with error above\n"
    "  1/255 and 4/255, on linear RGB in [0, 1].\n";

int runCompareCommand(const std::vector<std::string>& arguments) {
    try {
        CommandLine line = CommandLine::parse(arguments, {"--heatmap"}, {"--json"});
        if (line.positionals.size() != 2) throw UsageError("expected two images");
        std::optional<std::string> heatmap = line.outputPath("--heatmap", {".png", ".pfm"});
        Image a = readImage(line.positionals[0]), b = readImage(line.positionals[1]);
        if (a.width != b.width || a.height != b.height)
            throw InputError(line.positionals[1], "size",
                             std::to_string(b.width) + "x" + std::to_string(b.height) + " differs from " +
                                 line.positionals[0] + " (" + std::to_string(a.width) + "x" + std::to_string(a.height) + ")");
        ErrorMetrics error = compareImages(a, b);
        std::printf("%s\n", error.line().c_str());
        if (line.has("--json")) std::printf("%s\n", error.json().c_str());
        if (heatmap) writeImage(errorHeatmap(a, b), *heatmap);
    } catch (const UsageError& error) {
        std::cerr << "dovetail compare: " << error.what() << "\n\n" << kCompareUsage;
        return 2;
    } catch (const InputError& error) {
        std::cerr << "dovetail compare: " << error.what() << "\n";
        return 2;
    }
    return 0;
}

}  // namespace dovetail
