#include "app/view_command.h"

#include <iostream>
#include <memory>
#include <optional>

#include "app/command_line.h"
#include "app/quality_budget.h"
#include "io/input_error.h"
#include "io/scene_file.h"
#include "render/gl_context.h"
#include "render/slab_renderer.h"
#include "ui/viewer.h"
#include "ui/viewer_window.h"

namespace dovetail {

// The viewer's options, read strictly (the whole word, nothing else) before a
// window opens; ui/viewer.cpp keeps the usage text.
int runViewCommand(const std::vector<std::string>& arguments) {
    ViewerOptions options;
    std::optional<double> maxError;
    try {
        CommandLine line =
            CommandLine::parse(arguments, {"--screenshot", "--frames", "--target-ms", "--max-error", "--state-file", "--record"}, {"--verbose"});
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
        maxError = parseMaxError(line);
    } catch (const UsageError& error) {
        std::cerr << "dovetail view: " << error.what() << "\n\n" << kViewUsage;
        return 2;
    }
    // The idle quality by budget, chosen offscreen before the window opens
    // (app/quality_budget.h; the drag's quality follows --target-ms).
    if (maxError) {
        try {
            Scene scene = loadSceneFile(options.scenePath);
            std::unique_ptr<GLContext> context = createContext("auto");
            SlabRenderer renderer;
            renderer.setScene(scene);
            BudgetChoice choice = chooseForMaxError(renderer, scene, *maxError, ReferenceOptions{});
            options.idleSlices = choice.slices;
            std::cerr << "dovetail view: " << choice.line() << "\n";
        } catch (const InputError& error) {
            std::cerr << "dovetail view: " << error.what() << "\n";
            return 2;
        } catch (const std::exception& error) {
            std::cerr << "dovetail view: " << error.what() << "\n";
            return 1;
        }
    }
    return runViewerWindow(options);
}

}  // namespace dovetail
