#pragma once
// Reading a scene file off the UI thread, so the window opens at once and
// shows progress while the readers run (tests/ui/viewer_logic_test.cpp).
#include <chrono>
#include <functional>
#include <future>
#include <optional>
#include <string>

#include "scene/scene.h"

namespace dovetail {

struct LoadedScene {
    std::string path;
    Scene scene;        // valid when error is empty
    std::string error;  // the reader's message (it names the file and the field)
};

class SceneLoading {
public:
    // Starts reading `path` on a thread of its own (one load at a time: a
    // second start waits for the first to finish). `read`, when given,
    // reads the scene in place of the file (a session's copy of its start).
    void start(const std::string& path, std::function<Scene()> read = {});
    bool running() const { return future_.valid(); }
    const std::string& path() const { return path_; }
    double secondsRunning() const;
    // The result once the reader is done (then running() is false); nullopt while it runs.
    std::optional<LoadedScene> take();

private:
    std::string path_;
    std::future<LoadedScene> future_;
    std::chrono::steady_clock::time_point started_;
};

}  // namespace dovetail
