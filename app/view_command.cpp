#include "app/view_command.h"

#include <iostream>

#include "app/command_line.h"
#include "scene/render_settings.h"
#include "ui/viewer.h"
#include "ui/viewer_window.h"

namespace dovetail {

// The viewer's options, read strictly (the whole word, nothing else) before a
// window opens; ui/viewer.cpp keeps the usage text.
int runViewCommand(const std::vector<std::string>& arguments) {
    ViewerOptions options;
    try {
        CommandLine line =
            CommandLine::parse(arguments, {"--screenshot", "--frames", "--target-ms", "--state-file", "--record", "--msaa",
                                          "--width", "--height"}, {"--verbose"});
        if (line.positionals.size() != 1) throw UsageError("expected one scene file");
        options.scenePath = line.positionals[0];
        options.frames = line.integer("--frames", 1, 1000000).value_or(0);
        options.screenshot = line.outputPath("--screenshot", {".png", ".pfm"}).value_or("");
        options.stateFile = line.value("--state-file").value_or("");
        options.recordPath = line.value("--record").value_or("");
        if (!options.screenshot.empty() && options.frames == 0 && options.stateFile.empty())
            throw UsageError("--screenshot needs --frames N");
        options.targetMs = line.number("--target-ms").value_or(60.0);
        if (!(options.targetMs >= 1.0 && options.targetMs <= 10000.0))
            throw UsageError("--target-ms: expected milliseconds from 1 to 10000");
        options.verbose = line.has("--verbose");
        options.width = line.integer("--width", 1, kMaxImageSide).value_or(0);
        options.height = line.integer("--height", 1, kMaxImageSide).value_or(0);
        if (auto msaa = line.integer("--msaa", 1, 16)) {
            if (*msaa & (*msaa - 1)) throw UsageError("--msaa: expected 1, 2, 4, 8 or 16");
            options.msaa = *msaa;
        }
    } catch (const UsageError& error) {
        std::cerr << "dovetail view: " << error.what() << "\n\n" << kViewUsage;
        return 2;
    }
    return runViewerWindow(options);
}

}  // namespace dovetail
