#include "app/view_command.h"

#include <iostream>

#include "app/command_line.h"
#include "app/context_limits.h"
#include "ui/viewer.h"

namespace dovetail {

const char* const kViewUsage =
    "dovetail view SCENE.json [--screenshot OUT.png|OUT.pfm --frames N] [--verbose]\n"
    "  --frames N       close after N frames (with --screenshot: of the window as shown)\n"
    "  --verbose        say on stderr when a frame is rendered and when the viewer then waits for input\n";

int runViewCommand(const std::vector<std::string>& arguments) {
    ViewerOptions options;
    try {
        CommandLine line = CommandLine::parse(arguments, {"--screenshot", "--frames"}, {"--verbose"});
        if (line.positionals.size() != 1) throw UsageError("expected one scene file");
        options.scenePath = line.positionals[0];
        options.frames = line.integer("--frames", 1, 1000000).value_or(0);
        options.screenshot = line.outputPath("--screenshot", {".png", ".pfm"}).value_or("");
        if (!options.screenshot.empty() && options.frames == 0) throw UsageError("--screenshot needs --frames N");
        options.verbose = line.has("--verbose");
    } catch (const UsageError& error) {
        std::cerr << "dovetail view: " << error.what() << "\n\n" << kViewUsage;
        return 2;
    }
    // Asked of the window's context once it exists, before the scene is uploaded.
    options.contextRefuses = [](const RenderSettings& settings) {
        return contextRefuses(settings, queryContextLimits());
    };
    return runViewer(options);
}

}  // namespace dovetail
