#include "app/view_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "app/command_line.h"
#include "scene/render_settings.h"
#include "io/input_error.h"
#include "io/session_file.h"
#include "io/session_scene.h"
#include "app/quality_budget.h"
#include "io/scene_file.h"
#include "render/gl_context.h"
#include "render/slab_renderer.h"
#include "ui/viewer_window.h"

namespace dovetail {

const char* const kViewUsage =
    "usage: dovetail view SCENE.json [--target-ms MS] [--screenshot OUT.png|pfm --frames N]\n"
    "                                [--state-file STATE.json [--screenshot OUT.png|pfm]] [--record S.jsonl]\n"
    "                                [--msaa S] [--width W --height H]\n"
    "  --target-ms MS      frame time to hold while dragging (default 60)\n"
    "  --msaa S, --width W, --height H  replace the plan's render settings (as many as the\n"
    "                      GL context gives: else exit 2)\n"
    "  --max-error E       idle quality: the fewest slices whose RMSE against the exact reference is at\n"
    "                      most E (linear RGB 0..1; chosen offscreen before the window opens); the\n"
    "                      panel then says each frame's RMSE as that choice's error model estimates it\n"
    "  --frames N          quit after N frames of the scene, writing --screenshot\n"
    "  --state-file PATH   for tests: F12 writes the viewer's state (and --screenshot)\n"
    "  --record S.jsonl    record every edit of the scene, the camera included, as a session\n"
    "                      (docs/session-format.md; dovetail replay renders it)\n"
    "usage: dovetail view [SCENE.json] --replay S.jsonl [--force] [options above]\n"
    "  --replay S.jsonl    play a session on its scene: Play / Pause (Space), step ('.' ','), scrub, speed ('[' ']');\n"
    "                      any edit takes over; Record in the panel continues the session from there\n"
    "  --force             replay on a scene file whose SHA-256 is not the recorded one (warns; sessions of\n"
    "                      format 1 only: later ones carry the scene they started from)\n";

namespace {

namespace fs = std::filesystem;

// `--replay S.jsonl`: the session's scene is the one opened; a scene given as
// well must be that file. Its hash is checked as `dovetail replay` checks it.
// Throws InputError (the session unreadable, its scene missing or changed).
std::string replayedScene(const std::string& sessionPath, const std::string& givenScene, bool force) {
    SessionFile session = readSessionFile(sessionPath);
    for (const std::string& warning : session.warnings) std::cerr << "dovetail view: warning: " << warning << "\n";
    std::string scenePath = sessionScenePath(session);
    const bool carriesScene = !session.header.sceneJson.is_null();
    if (!givenScene.empty() && !(fs::exists(givenScene) && fs::exists(scenePath) && fs::equivalent(givenScene, scenePath)))
        throw InputError(sessionPath, "line 1: scene",
                         "the session replays " + scenePath + ", not " + givenScene + " (leave the scene out)");
    // With its own copy (format 2) the window replays from that, whatever
    // the file holds now (a broken copy is the window's message: reading it
    // here would read the volumes twice); else the file must be the one recorded.
    if (!carriesScene) {
        if (!fs::exists(scenePath))
            throw InputError(sessionPath, "line 1: scene", "the scene file " + scenePath + " does not exist");
        std::string hash = fileSha256(scenePath);
        if (hash != session.header.sceneSha256) {
            std::string message = "the scene file " + scenePath + " is not the one recorded (SHA-256 " + hash +
                                  ", recorded " + session.header.sceneSha256 + ")";
            if (!force) throw InputError(sessionPath, "line 1: scene_sha256", message + "; --force replays it anyway");
            std::cerr << "dovetail view: warning: " << sessionPath << ": " << message << "\n";
        }
    }
    return givenScene.empty() ? scenePath : givenScene;
}

}  // namespace

// The viewer's options, read strictly (the whole word, nothing else) before a
// window opens (kViewUsage above says them).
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
            // At the view's size: the error (and the model said of each frame) is that image's.
            if (options.width > 0) scene.render.width = options.width;
            if (options.height > 0) scene.render.height = options.height;
            std::unique_ptr<GLContext> context = createContext("auto");
            SlabRenderer renderer;
            renderer.setScene(scene);
            BudgetChoice choice = chooseForMaxError(renderer, scene, *maxError, ReferenceOptions{});
            options.idleSlices = choice.slices;
            if (choice.errorFit.c > 0.0) options.errorModel = choice.errorFit;  // c = 0: no error measured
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
