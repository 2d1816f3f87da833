#include "app/view_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "app/command_line.h"
#include "scene/render_settings.h"
#include "io/input_error.h"
#include "io/session_file.h"
#include "app/quality_budget.h"
#include "io/scene_file.h"
#include "render/gl_context.h"
#include "render/slab_renderer.h"
#include "ui/viewer.h"
#include "ui/viewer_window.h"

namespace dovetail {
namespace {

namespace fs = std::filesystem;

// `--replay S.jsonl`: the session's scene is the one opened; a scene given as
// well must be that file. Its hash is checked as `dovetail replay` checks it.
// Throws InputError (the session unreadable, its scene missing or changed).
std::string replayedScene(const std::string& sessionPath, const std::string& givenScene, bool force) {
    SessionFile session = readSessionFile(sessionPath);
    for (const std::string& warning : session.warnings) std::cerr << "dovetail view: warning: " << warning << "\n";
    std::string scenePath = (fs::path(session.directory) / session.header.scene).string();
    if (!fs::exists(scenePath))
        throw InputError(sessionPath, "line 1: scene", "the scene file " + scenePath + " does not exist");
    if (!givenScene.empty() && !(fs::exists(givenScene) && fs::equivalent(givenScene, scenePath)))
        throw InputError(sessionPath, "line 1: scene",
                         "the session replays " + scenePath + ", not " + givenScene + " (leave the scene out)");
    std::string hash = fileSha256(scenePath);
    if (hash != session.header.sceneSha256) {
        std::string message = "the scene file " + scenePath + " is not the one recorded (SHA-256 " + hash +
                              ", recorded " + session.header.sceneSha256 + ")";
        if (!force) throw InputError(sessionPath, "line 1: scene_sha256", message + "; --force replays it anyway");
        std::cerr << "dovetail view: warning: " << sessionPath << ": " << message << "\n";
    }
    return givenScene.empty() ? scenePath : givenScene;
}

}  // namespace

// The viewer's options, read strictly (the whole word, nothing else) before a
// window opens; ui/viewer.cpp keeps the usage text.
int runViewCommand(const std::vector<std::string>& arguments) {
    ViewerOptions options;
    std::optional<double> maxError;
    try {
        CommandLine line = CommandLine::parse(
            arguments, {"--screenshot", "--frames", "--target-ms", "--state-file", "--record", "--replay", "--max-error", "--msaa",
                        "--width", "--height"},
            {"--verbose", "--force"});
        options.replayPath = line.value("--replay").value_or("");
        if (options.replayPath.empty() && line.positionals.size() != 1) throw UsageError("expected one scene file");
        if (!options.replayPath.empty() && line.positionals.size() > 1) throw UsageError("expected at most one scene file");
        if (line.has("--force") && options.replayPath.empty()) throw UsageError("--force needs --replay");
        options.scenePath = line.positionals.empty() ? "" : line.positionals[0];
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
        if (!options.replayPath.empty())
            options.scenePath = replayedScene(options.replayPath, options.scenePath, line.has("--force"));
        maxError = parseMaxError(line);
    } catch (const UsageError& error) {
        std::cerr << "dovetail view: " << error.what() << "\n\n" << kViewUsage;
        return 2;
    } catch (const InputError& error) {
        std::cerr << "dovetail view: " << error.what() << "\n";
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
