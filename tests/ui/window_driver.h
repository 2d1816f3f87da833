#pragma once
// Drives `dovetail view` in a virtual X server with real X input (xdotool's
// XTEST events, as a mouse and keyboard make them), and reads the state the
// viewer writes on F12 (--state-file). For tests/ui/window_test.cpp.
#include <string>
#include <vector>
#include <sys/types.h>

#include <nlohmann/json.hpp>

namespace dovetail::test {

// An Xvfb of its own (a free display number, chosen by Xvfb), for the test's
// lifetime; DISPLAY is set for the processes started after it.
class VirtualDisplay {
public:
    VirtualDisplay();
    ~VirtualDisplay();
    bool ok() const { return pid_ > 0 && !name_.empty(); }
    const std::string& name() const { return name_; }

private:
    pid_t pid_ = -1;
    std::string name_;
};

class ViewerProcess {
public:
    // Starts `dovetail view SCENE --state-file STATE [--screenshot SHOT] [EXTRA...]`.
    ViewerProcess(const std::string& scene, const std::string& stateFile, const std::string& screenshot = "",
                  const std::vector<std::string>& extra = {});
    ~ViewerProcess();

    // The window's X id once it is mapped (empty when it never was).
    const std::string& window() const { return window_; }
    // Runs `xdotool ARGS`; false when it failed.
    bool xdotool(const std::string& arguments) const;
    // Presses F12 and waits for the state it writes (the viewer writes it once
    // every frame asked for is drawn at full quality). Empty json on timeout.
    nlohmann::json state(double timeoutSeconds = 90.0);
    // Moves the pointer to a window pixel (real motion events).
    void moveTo(double x, double y) const;
    // A press at `from`, motion in steps to `to`, a release.
    void drag(double fromX, double fromY, double toX, double toY, const std::string& heldKey = "") const;
    void key(const std::string& keys) const;
    // The window's close button, as a window manager reports it: a
    // WM_DELETE_WINDOW message (Xvfb runs no window manager to draw the button).
    void closeButton() const;
    // Waits for the viewer to exit; its exit code, or -1 on timeout.
    int waitForExit(double timeoutSeconds = 30.0);
    bool running();
    std::string log() const;

private:
    pid_t pid_ = -1;
    std::string stateFile_, logFile_, window_;
    int windowX_ = 0, windowY_ = 0;
    int statesSeen_ = 0;
    int exitCode_ = -1;
};

// A fresh folder under the system's temporary one.
std::string makeTemporaryFolder(const std::string& stem);

}  // namespace dovetail::test
