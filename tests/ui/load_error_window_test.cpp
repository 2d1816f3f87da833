// A scene that fails to load, as a user meets it: the error dialog is drawn
// with no input at all. The idle loop drew one frame after the load and then
// waited for input, while an ImGui popup is measured (hidden) in the frame
// after it opens and drawn in the one after that: the window showed "No scene
// loaded" and the dialog only once the pointer moved.
#include <gtest/gtest.h>

#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "tests/ui/window_driver.h"

namespace dovetail {
namespace {

using test::ViewerProcess;
using test::VirtualDisplay;

// A volume that takes a moment to build (the load ends after the window is
// up and idle), then a mesh whose file is not there.
const char* const kBrokenScene = R"({
  "volumes": [{"name": "noise", "procedural": {"kind": "noise", "dims": [160, 160, 160], "value": 1},
               "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.1]]}}],
  "meshes": [{"name": "plate", "file": "no_such_plate.stl"}],
  "camera": {"eye": [0, 0, 400], "center": [80, 80, 80]},
  "render": {"width": 320, "height": 320, "slices": 16}
})";

// Pixels of the dialog's title bar: ImGui's dark style, TitleBgActive (0.16, 0.29, 0.48), in 8 bits.
int titleBarPixels(const std::string& window) {
    Display* display = XOpenDisplay(nullptr);
    if (!display) return -1;
    const Window id = std::strtoul(window.c_str(), nullptr, 10);
    XWindowAttributes attributes;
    int count = -1;
    if (XGetWindowAttributes(display, id, &attributes)) {
        XImage* image = XGetImage(display, id, 0, 0, attributes.width, attributes.height, AllPlanes, ZPixmap);
        if (image) {
            count = 0;
            for (int y = 0; y < attributes.height; ++y)
                for (int x = 0; x < attributes.width; ++x) {
                    unsigned long pixel = XGetPixel(image, x, y);
                    int r = (pixel >> 16) & 0xff, g = (pixel >> 8) & 0xff, b = pixel & 0xff;
                    // 0.16 * 255 = 40.8, 0.29 * 255 = 74.0, 0.48 * 255 = 122.4: one step either way for rounding.
                    if (std::abs(r - 41) <= 1 && std::abs(g - 74) <= 1 && std::abs(b - 122) <= 1) ++count;
                }
            XDestroyImage(image);
        }
    }
    XCloseDisplay(display);
    return count;
}

TEST(LoadErrorWindowTest, TheDialogIsDrawnWithoutInput) {
    VirtualDisplay display;
    ASSERT_TRUE(display.ok()) << "no Xvfb";
    const std::string folder = test::makeTemporaryFolder("dovetail-load-error");
    ASSERT_FALSE(folder.empty());
    const std::string scene = folder + "/broken.json";
    std::ofstream(scene) << kBrokenScene;
    ViewerProcess viewer(scene, folder + "/state.json");
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    // No input from here on: only what the viewer draws by itself.
    int pixels = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
        pixels = titleBarPixels(viewer.window());
        ASSERT_GE(pixels, 0) << "the window could not be read";
        if (pixels > 100) break;  // the title bar is some 20 x 400 pixels
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    EXPECT_GT(pixels, 100) << "no dialog drawn\n" << viewer.log();
    std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace dovetail
