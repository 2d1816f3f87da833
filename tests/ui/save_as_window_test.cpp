// File: Save as from the keyboard, as a user types it: Ctrl+Shift+S, the new
// path, Enter. Enter was missed when its press and release came within one
// frame (ImGui 1.86 reads the key's state once a frame; a frame on a loaded
// llvmpipe takes long enough): the dialog stayed and nothing was saved.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include <sys/types.h>

#include "io/scene_file.h"
#include "tests/ui/window_driver.h"

namespace dovetail {
namespace {

using test::ViewerProcess;
using test::VirtualDisplay;

const char* const kScene = R"({
  "meshes": [{"name": "plate", "procedural": {"kind": "box", "size": [30, 20, 4]},
              "transform": {"translate": [5, 0, 0]}, "color": [1.0, 0.7, 0.2, 0.6]}],
  "camera": {"eye": [0, 0, 200], "center": [0, 0, 0], "fov_deg": 30},
  "render": {"width": 200, "height": 200, "slices": 8}
})";

// The process behind a window, as GLFW tells the X server (_NET_WM_PID).
pid_t windowProcess(const std::string& window) {
    FILE* pipe = ::popen(("xdotool getwindowpid " + window).c_str(), "r");
    if (!pipe) return -1;
    long pid = -1;
    if (std::fscanf(pipe, "%ld", &pid) != 1) pid = -1;
    ::pclose(pipe);
    return static_cast<pid_t>(pid);
}

TEST(SaveAsWindowTest, CtrlShiftSTheNewPathAndEnterWriteThePlan) {
    VirtualDisplay display;
    ASSERT_TRUE(display.ok()) << "no Xvfb";
    const std::string folder = test::makeTemporaryFolder("dovetail-save-as");
    ASSERT_FALSE(folder.empty());
    const std::string scene = folder + "/scene.json", saved = folder + "/saved_plan.json";
    std::ofstream(scene) << kScene;
    ViewerProcess viewer(scene, folder + "/state.json");
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    ASSERT_TRUE(viewer.state()["loaded"]) << viewer.log();
    viewer.key("ctrl+shift+s");
    std::this_thread::sleep_for(std::chrono::seconds(1));
    // The field holds the scene's path, focused: replace it.
    viewer.key("ctrl+a");
    viewer.key("BackSpace");
    ASSERT_TRUE(viewer.xdotool("type --delay 30 '" + saved + "'"));
    // Enter's press and release reach the viewer together, as they do during a slow frame: it is
    // stopped while xdotool sends them, so one poll delivers both.
    const pid_t pid = windowProcess(viewer.window());
    ASSERT_GT(pid, 0);
    ASSERT_EQ(::kill(pid, SIGSTOP), 0);
    viewer.key("Return");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ASSERT_EQ(::kill(pid, SIGCONT), 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!std::filesystem::exists(saved) && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ASSERT_TRUE(std::filesystem::exists(saved)) << "Enter did not save\n" << viewer.log();
    EXPECT_EQ(loadSceneFile(saved).meshes[0].transform[3][0], 5.0);
    nlohmann::json state = viewer.state();
    EXPECT_EQ(state["path"], saved);
    EXPECT_FALSE(state["modified"]);
    viewer.key("ctrl+q");
    EXPECT_EQ(viewer.waitForExit(), 0) << viewer.log();
    std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace dovetail
