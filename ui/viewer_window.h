#pragma once
// The planning workstation's window: the loop that reads input, lets the
// panels and handles edit the document, renders at the quality the moment
// allows, and presents (through render/window_present.h: no GL here).
#include <optional>
#include <string>

#include "render/quality_model.h"

namespace dovetail {

struct ViewerOptions {
    std::string scenePath;
    std::string screenshot;  // with frames: written after that many frames; with stateFile: on F12
    int frames = 0;          // > 0: quit after this many frames of the loaded scene
    double targetMs = 60.0;  // the frame time to hold while the user drags
    int idleSlices = 0;      // > 0: the scene's slices replaced (view --max-error, app/quality_budget.h)
    std::optional<PowerLaw> errorModel;  // view --max-error: the error fitted then, said of each frame
    // For the window tests: F12 writes the viewer's state here as JSON (and
    // the window image to `screenshot` when given), once every pending frame
    // is drawn at full quality.
    std::string stateFile;
    bool verbose = false;  // say on stderr when a frame is rendered, and when it then waits for input
    // Records the first scene opened as a session (edit/session_recorder.h).
    std::string recordPath;
    // From the command line, > 0: the plan's render.msaa, render.width and
    // render.height replaced. Beyond the window context's limits the viewer
    // exits with 2 before its window shows.
    int msaa = 0, width = 0, height = 0;
    // Plays this session (ui/replay_timeline.h) on its scene, `scenePath`.
    std::string replayPath;
};

// Returns the exit code (0; 1 when no window can be opened; 2 when the
// command line asks more than its context gives).
int runViewerWindow(const ViewerOptions& options);

}  // namespace dovetail
