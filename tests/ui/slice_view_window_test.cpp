// The slice views in the workstation's window, driven by real X input: F6
// opens them, a click in the axial view moves the linked cursor to the world point under
// it (patient left on the image right, anterior up), the coronal and
// sagittal views follow, and the 3D view marks the point.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "io/image_file.h"
#include "tests/ui/window_driver.h"

namespace dovetail {
namespace {

using test::ViewerProcess;
using test::VirtualDisplay;

// A 64 mm box volume placed as read (bounds [0, 64]^3: world = LPS), a sphere
// of radius 10 at its centre, and a camera above it (looking down -z, world x
// to the image's right, y up) 268 mm from the plane z = 32.
const char* const kScene = R"({
  "volumes": [{"name": "gel", "procedural": {"kind": "box", "dims": [16, 16, 16], "spacing": [4, 4, 4], "value": 1},
               "transfer_function": {"points": [[0, 0.2, 0.5, 1.0, 0.01], [1, 0.2, 0.5, 1.0, 0.01]]}}],
  "meshes": [{"name": "ball", "procedural": {"kind": "sphere", "radius": 10},
              "transform": {"translate": [32, 32, 32]}, "color": [1.0, 0.4, 0.2, 0.5]}],
  "camera": {"eye": [32, 32, 300], "center": [32, 32, 32], "up": [0, 1, 0], "fov_deg": 30},
  "render": {"width": 400, "height": 400, "slices": 32, "msaa": 1}
})";
const glm::dvec3 kCentre(32.0);
constexpr double kField = 64.0;  // the box's extent in every patient plane

struct Rect {
    double x, y, width, height;
};
Rect rectOf(const nlohmann::json& view) {
    const nlohmann::json& r = view.at("rect");
    return {r[0].get<double>(), r[1].get<double>(), r[2].get<double>(), r[3].get<double>()};
}
glm::dvec3 cursorOf(const nlohmann::json& state) {
    const nlohmann::json& c = state.at("slices").at("cursor");
    return {c[0].get<double>(), c[1].get<double>(), c[2].get<double>()};
}

class SliceViewWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(display.ok()) << "no Xvfb";
        folder = test::makeTemporaryFolder("dovetail-slices");
        ASSERT_FALSE(folder.empty());
    }
    void TearDown() override { std::filesystem::remove_all(folder); }
    VirtualDisplay display;
    std::string folder;
};

TEST_F(SliceViewWindowTest, ClickInTheAxialViewMovesTheLinkedCursor) {
    const std::string scene = folder + "/slices.json", shot = folder + "/shot.png";
    std::ofstream(scene) << kScene;
    ViewerProcess viewer(scene, folder + "/state.json", shot);
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    nlohmann::json closed = viewer.state();
    ASSERT_FALSE(closed.empty()) << viewer.log();
    EXPECT_FALSE(closed.contains("slices")) << "the slice views open on F6 (View: Slice views)";
    viewer.key("F6");
    nlohmann::json opened = viewer.state();
    ASSERT_FALSE(opened.empty()) << viewer.log();
    // The window grows for the slice column; until the X server's resize
    // reaches the viewer (late under load) a frame may lay the views out in
    // the old size: read again until the column has room (a few frames).
    for (int read = 0; read < 20 && opened.contains("slices") &&
                       rectOf(opened["slices"]["views"]["axial"]).width <= 60.0; ++read) {
        opened = viewer.state();
        ASSERT_FALSE(opened.empty()) << viewer.log();
    }
    // The 3D view keeps the plan's size; the slices open in a column right of it.
    EXPECT_EQ(opened["image"]["width"], 400);
    const nlohmann::json& views = opened["slices"]["views"];
    const Rect axial = rectOf(views["axial"]), coronal = rectOf(views["coronal"]), sagittal = rectOf(views["sagittal"]);
    EXPECT_GE(axial.x, opened["image"]["x"].get<double>() + 400);
    ASSERT_GT(axial.width, 60.0);
    EXPECT_EQ(axial.width, axial.height);
    EXPECT_GT(coronal.y, axial.y + axial.height - 1);
    EXPECT_GT(sagittal.y, coronal.y + coronal.height - 1);
    // The cursor starts at the volume's centre; the ball's outline is one closed loop in each view.
    EXPECT_NEAR(glm::length(cursorOf(opened) - kCentre), 0.0, 1e-9);
    for (const char* name : {"axial", "coronal", "sagittal"}) {
        ASSERT_EQ(views[name]["outlines"].size(), 1u) << name;
        EXPECT_TRUE(views[name]["outlines"][0]["closed"]) << name;
    }

    // A click a quarter of the view right of its centre and a quarter above:
    // the pointer's position (a pixel corner) is the point. The field (64 mm)
    // spans the view's width: 64 / width mm per pixel.
    const double clickX = std::round(axial.x + 0.75 * axial.width), clickY = std::round(axial.y + 0.25 * axial.height);
    viewer.moveTo(clickX, clickY);
    viewer.xdotool("click 1");
    nlohmann::json clicked = viewer.state();
    ASSERT_FALSE(clicked.empty()) << viewer.log();
    const double millimetresPerPixel = kField / axial.width;
    const double right = (clickX - axial.x - 0.5 * axial.width) * millimetresPerPixel;
    const double up = -(clickY - axial.y - 0.5 * axial.height) * millimetresPerPixel;
    const glm::dvec3 cursor = cursorOf(clicked);
    // Patient left (+x) on the image's right, anterior (-y) up, the axial plane kept.
    // Float window coordinates: 1e-3 mm is thousands of ulps at 64 mm.
    EXPECT_NEAR(cursor.x, kCentre.x + right, 1e-3);
    EXPECT_NEAR(cursor.y, kCentre.y - up, 1e-3);
    EXPECT_NEAR(cursor.z, kCentre.z, 1e-9);
    ASSERT_GT(right, 10.0);
    // The other views follow: the coronal shows the new x on its right half
    // (left on the right), the sagittal the new y, anterior, on its left half.
    auto cursorPixel = [&](const char* name) {
        const nlohmann::json& at = clicked["slices"]["views"][name]["cursor"];
        return glm::dvec2(at[0].get<double>(), at[1].get<double>());
    };
    EXPECT_NEAR(cursorPixel("coronal").x, clickX, 1e-2);
    EXPECT_NEAR(cursorPixel("coronal").y, coronal.y + 0.5 * coronal.height, 1e-2);
    EXPECT_NEAR(cursorPixel("sagittal").x, sagittal.x + 0.5 * sagittal.width - up / millimetresPerPixel, 1e-2);
    EXPECT_NEAR(cursorPixel("axial").x, clickX, 1e-2);
    EXPECT_NEAR(cursorPixel("axial").y, clickY, 1e-2);
    // Their planes moved with it: the coronal plane y = cursor.y and the
    // sagittal x = cursor.x now pass more than 10 mm from the ball's centre,
    // missing it; the axial plane still cuts it.
    ASSERT_GT(std::abs(cursor.y - kCentre.y), 10.0);
    EXPECT_EQ(clicked["slices"]["views"]["coronal"]["outlines"].size(), 0u);
    EXPECT_EQ(clicked["slices"]["views"]["sagittal"]["outlines"].size(), 0u);
    EXPECT_EQ(clicked["slices"]["views"]["axial"]["outlines"].size(), 1u);

    // The 3D view marks it: from above, at 268 mm, one pixel spans
    // 2 * 268 tan(15 deg) / 400 mm (scene/view_ray.h); the marker's ring
    // (radius 7) and cross are drawn in the cursor's colour (255, 220, 60).
    Image screenshot = readImage(shot);
    const double viewMillimetresPerPixel = 2.0 * 268.0 * std::tan(15.0 * std::numbers::pi / 180.0) / 400.0;
    const double markX = opened["image"]["x"].get<double>() + 200.0 + right / viewMillimetresPerPixel;
    const double markY = 200.0 + up / viewMillimetresPerPixel;  // anterior (-y) is down here: the camera's up is +y
    int marked = 0;
    for (int y = int(markY) - 12; y <= int(markY) + 12; ++y)
        for (int x = int(markX) - 12; x <= int(markX) + 12; ++x) {
            const glm::vec4 p = screenshot.at(x, y);
            marked += p.r > 0.85f && p.g > 0.7f && p.b < 0.45f;
        }
    EXPECT_GT(marked, 10) << "no cursor mark around (" << markX << ", " << markY << ") in " << shot;
    viewer.key("ctrl+q");
    EXPECT_EQ(viewer.waitForExit(), 0) << viewer.log();
}

}  // namespace
}  // namespace dovetail
