#include "ui/viewer.h"

#include <cstdlib>
#include <iostream>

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
    "                      most E (linear RGB 0..1; chosen offscreen before the window opens)\n"
    "  --frames N          quit after N frames of the scene, writing --screenshot\n"
    "  --state-file PATH   for tests: F12 writes the viewer's state (and --screenshot)\n"
    "  --record S.jsonl    record every edit of the scene, the camera included, as a session\n"
    "                      (docs/session-format.md; dovetail replay renders it)\n"
    "usage: dovetail view [SCENE.json] --replay S.jsonl [--force] [options above]\n"
    "  --replay S.jsonl    play a session on its scene: Play / Pause (Space), step ('.' ','), scrub, speed ('[' ']');\n"
    "                      any edit takes over; Record in the panel continues the session from there\n"
    "  --force             replay on a scene file whose SHA-256 is not the recorded one (warns)\n";

int runViewer(const std::vector<std::string>& arguments) {
    ViewerOptions options;
    auto fail = [](const std::string& message) {
        std::cerr << "dovetail view: " << message << "\n" << kViewUsage;
        return 2;
    };
    for (size_t i = 0; i < arguments.size(); ++i) {
        const std::string& word = arguments[i];
        const bool hasValue = i + 1 < arguments.size();
        if (word == "--screenshot" && hasValue) options.screenshot = arguments[++i];
        else if (word == "--state-file" && hasValue) options.stateFile = arguments[++i];
        else if (word == "--record" && hasValue) options.recordPath = arguments[++i];
        else if (word == "--frames" && hasValue) {
            char* end = nullptr;
            long frames = std::strtol(arguments[++i].c_str(), &end, 10);
            if (*end || frames < 1 || frames > 1000000) return fail("--frames: expected a whole number from 1, got '" + arguments[i] + "'");
            options.frames = static_cast<int>(frames);
        } else if (word == "--target-ms" && hasValue) {
            char* end = nullptr;
            double ms = std::strtod(arguments[++i].c_str(), &end);
            if (*end || !(ms >= 1.0 && ms <= 10000.0)) return fail("--target-ms: expected milliseconds from 1 to 10000, got '" + arguments[i] + "'");
            options.targetMs = ms;
        } else if (options.scenePath.empty() && !word.empty() && word[0] != '-') {
            options.scenePath = word;
        } else {
            return fail("unexpected argument '" + word + "'");
        }
    }
    if (options.scenePath.empty()) return fail("expected a scene file");
    return runViewerWindow(options);
}

}  // namespace dovetail
