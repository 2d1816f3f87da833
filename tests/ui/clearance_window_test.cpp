// Clearance in the workstation's window, driven by real X input: a sphere
// measured to a box volume's threshold surface is dragged with its x arrow
// toward the box; the panel's minimum falls by the move and the sphere's
// pixels next to its nearest point turn from green to red.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "io/image_file.h"
#include "tests/ui/window_driver.h"

namespace dovetail {
namespace {

using test::ViewerProcess;
using test::VirtualDisplay;

// A 48 mm box of bone (every voxel 1, threshold 0.5), almost transparent; an
// unlit sphere of radius 12 whose nearest point to the box is 10 mm off its
// +x face; an orthographic view down -z, 100 mm over 300 pixels (3 px/mm).
// Nearest to the box is the sphere's -x pole, so the clearance line runs
// along the image's x from it.
const char* const kScene = R"({
  "volumes": [{"name": "bone", "procedural": {"kind": "box", "dims": [48, 48, 48], "value": 1},
               "transfer_function": {"points": [[0, 0.5, 0.5, 0.5, 0.001], [1, 0.5, 0.5, 0.5, 0.001]]}}],
  "meshes": [{"name": "ball", "procedural": {"kind": "sphere", "radius": 12, "segments": 48, "rings": 24},
              "transform": {"translate": [70, 24, 24]}, "color": [1, 1, 1, 1], "lit": false}],
  "camera": {"eye": [40, 24, 300], "center": [40, 24, 24], "up": [0, 1, 0], "projection": "orthographic",
             "ortho_height": 100},
  "render": {"width": 300, "height": 300, "slices": 32, "msaa": 1},
  "clearances": [{"mesh": "ball", "volume": "bone", "threshold": 0.5}]
})";

// Pixels of the sphere's disk on the box's side, at least 6 px from the
// clearance line (its overlay runs along the centre line) and from the
// handles (the x ring seen edge-on is the vertical line through the centre,
// the y ring the horizontal one; the arrows and squares lie right and up):
// how many are red and how many green (unlit: the band colours of
// scene/vertex_bands.h, in 8 bits). Seen from above, the red cap around the
// -x pole is a strip a few pixels wide along the disk's left edge.
struct BandPixels {
    int red = 0, green = 0;
};
BandPixels bandPixels(const Image& image, const nlohmann::json& state) {
    const double cx = state["handles"]["pivot"][0], cy = state["handles"]["pivot"][1];
    const double radius = 12.0 / state["handles"]["millimetres_per_pixel"].get<double>();
    BandPixels counts;
    for (int y = int(cy - radius) - 2; y < int(cy + radius) + 2; ++y)
        for (int x = int(cx - radius) - 2; x < int(cx) - 6; ++x) {
            if (std::abs(y + 0.5 - cy) < 6 || std::hypot(x + 0.5 - cx, y + 0.5 - cy) > radius + 1) continue;
            const glm::vec4 p = image.at(x, y);
            if (p.r > 0.6f && p.g < 0.3f && p.b < 0.3f) ++counts.red;
            if (p.g > 0.5f && p.r < 0.4f && p.b < 0.4f) ++counts.green;
        }
    return counts;
}

std::string pixelAt(const Image& image, const nlohmann::json& state) {
    const double cx = state["handles"]["pivot"][0], cy = state["handles"]["pivot"][1];
    const glm::vec4 p = image.at(int(cx) - 10, int(cy) + 10);
    return " at " + std::to_string(cx) + ", " + std::to_string(cy) + " of " + std::to_string(image.width) + "x" +
           std::to_string(image.height) + ": " + std::to_string(p.r) + " " + std::to_string(p.g) + " " + std::to_string(p.b);
}

// The viewer writes its state file, then the screenshot: the state is read
// at once, so the shot is waited for (removed before the state is asked for,
// read once it is whole).
Image freshShot(const std::string& path) {
    for (int i = 0; i < 200; ++i) {
        std::error_code error;
        const auto size = std::filesystem::file_size(path, error);
        if (!error && size > 0) {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            if (std::filesystem::file_size(path, error) == size && !error) return readImage(path);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return readImage(path);  // throws, naming it
}

nlohmann::json stateWithShot(ViewerProcess& viewer, const std::string& shot, Image& image) {
    std::filesystem::remove(shot);
    nlohmann::json state = viewer.state();
    if (!state.empty()) image = freshShot(shot);
    return state;
}

class ClearanceWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(display.ok()) << "no Xvfb";
        folder = test::makeTemporaryFolder("dovetail-clearance");
        ASSERT_FALSE(folder.empty());
    }
    void TearDown() override { std::filesystem::remove_all(folder); }
    VirtualDisplay display;
    std::string folder;
};

TEST_F(ClearanceWindowTest, DraggingTheSphereTowardTheBoneLowersTheMinimumAndTurnsItRed) {
    const std::string scene = folder + "/clearance.json", shot = folder + "/shot.pfm";
    std::ofstream(scene) << kScene;
    ViewerProcess viewer(scene, folder + "/state.json", shot);
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    nlohmann::json opened = viewer.state();
    ASSERT_FALSE(opened.empty()) << viewer.log();
    ASSERT_TRUE(opened["loaded"]) << opened.dump(2);
    ASSERT_EQ(opened["clearances"].size(), 1u) << opened.dump(2);
    // The distance transform is built off the UI thread: until it is, the set-up says so.
    Image image;
    for (int i = 0; i < 50 && opened["clearances"][0]["pending"].get<bool>(); ++i) opened = viewer.state();
    ASSERT_FALSE(opened["clearances"][0]["pending"].get<bool>());
    opened = stateWithShot(viewer, shot, image);  // the picture with the colouring
    const nlohmann::json before = opened["clearances"][0];
    ASSERT_TRUE(before["error"].get<std::string>().empty()) << before.dump();
    const double minimumBefore = before["minimum"];
    // 10 mm off the face, within the volume's bounds (half a voxel diagonal, and the face's place).
    EXPECT_NEAR(minimumBefore, 10.0, 1.5);
    EXPECT_EQ(before["band_counts"][0], 0);  // no vertex within 2 mm
    const BandPixels greenBefore = bandPixels(image, opened);
    EXPECT_EQ(greenBefore.red, 0);
    EXPECT_GT(greenBefore.green, 100) << pixelAt(image, opened);

    // The x arrow's shaft dragged 9 mm toward the box (snapped to 1 mm): 1 mm off the face.
    const nlohmann::json arrow = opened["handles"]["arrows"][0];
    const double sx = arrow["start"][0], sy = arrow["start"][1], tx = arrow["tip"][0], ty = arrow["tip"][1];
    const double length = std::hypot(tx - sx, ty - sy);
    const double pixelsPerMm = 1.0 / opened["handles"]["millimetres_per_pixel"].get<double>();
    const double gripX = sx + 0.6 * (tx - sx), gripY = sy + 0.6 * (ty - sy);
    const double pixels = 9.0 * pixelsPerMm;
    viewer.drag(gripX, gripY, gripX - pixels * (tx - sx) / length, gripY - pixels * (ty - sy) / length);
    nlohmann::json dragged = stateWithShot(viewer, shot, image);
    ASSERT_FALSE(dragged.empty()) << viewer.log();
    const double moved = opened["transform"][3].get<double>() - dragged["transform"][3].get<double>();
    EXPECT_NEAR(moved, 9.0, 1.0) << dragged["transform"].dump();
    const nlohmann::json after = dragged["clearances"][0];
    // The structure does not move: the minimum falls by the move, within the volume's bound both times.
    EXPECT_NEAR(minimumBefore - after["minimum"].get<double>(), moved, 2 * 0.5 * std::sqrt(3.0)) << after.dump();
    EXPECT_GT(after["band_counts"][0].get<int>(), 0) << after.dump();
    const BandPixels redAfter = bandPixels(image, dragged);
    EXPECT_GT(redAfter.red, 10) << "red " << redAfter.red << ", green " << redAfter.green << pixelAt(image, dragged);
    // The line starts on the sphere's -x pole and ends on the box, left of it.
    EXPECT_LT(after["structure_point"][0].get<double>(), after["mesh_point"][0].get<double>());
}

}  // namespace
}  // namespace dovetail
