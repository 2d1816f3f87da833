// The workstation's window as a user drives it: `dovetail view` in a virtual
// X server, real pointer and key events from xdotool (XTEST), the state the
// viewer writes on F12, the plan it saves, and its image against `dovetail render`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

#include "io/image_file.h"
#include "io/scene_file.h"
#include "io/scene_values.h"
#include "tests/ui/window_driver.h"

namespace dovetail {
namespace {

using test::ViewerProcess;
using test::VirtualDisplay;

// The plate faces a camera on +z, 200 mm away, looking at the origin: world x
// runs to the image's right along row 200, y up, z towards the viewer.
const char* const kPlanScene = R"({
  "volumes": [{"name": "gel", "procedural": {"kind": "box", "dims": [16, 16, 16], "spacing": [4, 4, 4], "value": 1},
               "transform": {"translate": [-32, -32, -32]},
               "transfer_function": {"points": [[0, 0.2, 0.5, 1.0, 0.01], [1, 0.2, 0.5, 1.0, 0.01]]}}],
  "meshes": [{"name": "plate", "procedural": {"kind": "box", "size": [30, 20, 4]},
              "transform": {"translate": [5, 0, 0]}, "color": [1.0, 0.7, 0.2, 0.6]}],
  "camera": {"eye": [0, 0, 200], "center": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 30},
  "render": {"width": 400, "height": 400, "slices": 32, "msaa": 1}
})";
constexpr double kStartX = 5.0;
// At the pivot's depth d = 200 mm one pixel spans 2 d tan(fov / 2) / height
// (scene/view_ray.h): 2 * 200 * tan(15 deg) / 400 = tan(15 deg) mm.
const double kMillimetresPerPixel = std::tan(15.0 * std::numbers::pi / 180.0);
constexpr double kDragPixels = 60.0;

std::string writeScene(const std::string& folder, const char* text) {
    std::string path = folder + "/plan.json";
    std::ofstream(path) << text;
    return path;
}

glm::dvec3 translation(const nlohmann::json& state) {
    const nlohmann::json& m = state.at("transform");  // row-major
    return {m[3].get<double>(), m[7].get<double>(), m[11].get<double>()};
}

struct Pixel {
    double x, y;
};
Pixel pixelOf(const nlohmann::json& point) { return {point[0].get<double>(), point[1].get<double>()}; }

// Where to grab the x arrow: on its shaft, between the squares (up to 40
// pixels out) and the cone (from 60), along its direction on screen.
Pixel arrowGrip(const nlohmann::json& state) {
    const nlohmann::json& arrow = state["handles"]["arrows"][0];
    Pixel start = pixelOf(arrow["start"]), tip = pixelOf(arrow["tip"]);
    double length = std::hypot(tip.x - start.x, tip.y - start.y);
    Pixel pivot = pixelOf(state["handles"]["pivot"]);
    return {pivot.x + 50.0 * (tip.x - start.x) / length, pivot.y + 50.0 * (tip.y - start.y) / length};
}

class WindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(display.ok()) << "no Xvfb";
        folder = test::makeTemporaryFolder("dovetail-window");
        ASSERT_FALSE(folder.empty());
    }
    void TearDown() override { std::filesystem::remove_all(folder); }
    VirtualDisplay display;
    std::string folder;
};

TEST_F(WindowTest, DragUndoRedoSaveAskAndReload) {
    const std::string plan = writeScene(folder, kPlanScene);
    ViewerProcess viewer(plan, folder + "/state.json");
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    nlohmann::json opened = viewer.state();
    ASSERT_FALSE(opened.empty()) << viewer.log();
    EXPECT_EQ(opened["title"], "Dovetail - " + plan);
    EXPECT_FALSE(opened["modified"]);
    EXPECT_EQ(opened["image"]["width"], 400);
    EXPECT_EQ(opened["image"]["height"], 400);
    ASSERT_EQ(opened["selected_mesh"], "plate");
    EXPECT_DOUBLE_EQ(translation(opened).x, kStartX);
    // The x arrow points to the image's right (world x is the camera's right).
    const nlohmann::json& arrow = opened["handles"]["arrows"][0];
    EXPECT_GT(arrow["tip"][0].get<double>() - arrow["start"][0].get<double>(), 70.0);
    EXPECT_NEAR(arrow["tip"][1].get<double>(), arrow["start"][1].get<double>(), 1e-6);

    // A snapped drag of 60 pixels: 60 tan(15 deg) = 16.08 mm, snapped to 1 mm.
    Pixel grip = arrowGrip(opened);
    viewer.drag(grip.x, grip.y, grip.x + kDragPixels, grip.y);
    nlohmann::json snapped = viewer.state();
    ASSERT_FALSE(snapped.empty()) << viewer.log();
    EXPECT_DOUBLE_EQ(translation(snapped).x, kStartX + 16.0);
    EXPECT_DOUBLE_EQ(translation(snapped).y, 0.0);
    EXPECT_DOUBLE_EQ(translation(snapped).z, 0.0);
    EXPECT_EQ(snapped["undo_count"], 1) << "a drag is one undo step";
    EXPECT_TRUE(snapped["modified"]);
    EXPECT_EQ(snapped["title"], "Dovetail - " + plan + "*");

    // Shift suspends snapping: exactly 60 pixels' worth. The cursor's rays
    // cross the axis itself (row 200 is the axis's image), so the closed form
    // is exact up to rounding (1e-9 mm over 16 mm).
    grip = arrowGrip(snapped);
    viewer.drag(grip.x, grip.y, grip.x + kDragPixels, grip.y, "shift");
    nlohmann::json unsnapped = viewer.state();
    const double unsnappedX = kStartX + 16.0 + kDragPixels * kMillimetresPerPixel;
    EXPECT_NEAR(translation(unsnapped).x, unsnappedX, 1e-9);
    EXPECT_EQ(unsnapped["undo_count"], 2);

    // Esc during a drag puts the start pose back and records nothing.
    grip = arrowGrip(unsnapped);
    viewer.moveTo(grip.x, grip.y);
    viewer.xdotool("mousedown 1");
    viewer.moveTo(grip.x + 15, grip.y);
    viewer.moveTo(grip.x + 30, grip.y);
    viewer.key("Escape");
    viewer.xdotool("mouseup 1");
    nlohmann::json cancelled = viewer.state();
    EXPECT_DOUBLE_EQ(translation(cancelled).x, translation(unsnapped).x);
    EXPECT_EQ(cancelled["undo_count"], 2);

    viewer.key("ctrl+z");
    nlohmann::json undone = viewer.state();
    EXPECT_DOUBLE_EQ(translation(undone).x, kStartX + 16.0);
    EXPECT_EQ(undone["redo_count"], 1);
    viewer.key("ctrl+shift+z");
    EXPECT_DOUBLE_EQ(translation(viewer.state()).x, translation(unsnapped).x);
    viewer.key("ctrl+z");
    EXPECT_DOUBLE_EQ(translation(viewer.state()).x, kStartX + 16.0);

    viewer.key("ctrl+s");
    viewer.moveTo(700, 20);  // the canvas's tooltip would cover part of the image
    nlohmann::json saved = viewer.state();
    EXPECT_FALSE(saved["modified"]);
    EXPECT_EQ(saved["title"], "Dovetail - " + plan);
    Scene reread = loadSceneFile(plan);
    ASSERT_EQ(reread.meshes.size(), 1u);
    EXPECT_EQ(reread.meshes[0].transform[3][0], kStartX + 16.0);

    // An arrow key nudges by the snapping step along the axis nearest the image's right.
    viewer.key("Right");
    nlohmann::json nudged = viewer.state();
    EXPECT_DOUBLE_EQ(translation(nudged).x, kStartX + 17.0);
    EXPECT_TRUE(nudged["modified"]);

    // Closing the window with an unsaved edit asks; Esc cancels and the window stays.
    viewer.closeButton();
    EXPECT_TRUE(viewer.state()["asking_to_save"]);
    viewer.key("Escape");
    nlohmann::json stayed = viewer.state();
    EXPECT_FALSE(stayed["asking_to_save"]);
    EXPECT_TRUE(viewer.running());
    // Ctrl+Q asks the same; Enter saves and quits.
    viewer.key("ctrl+q");
    EXPECT_TRUE(viewer.state()["asking_to_save"]);
    viewer.key("Return");
    EXPECT_EQ(viewer.waitForExit(), 0) << viewer.log();
    reread = loadSceneFile(plan);
    EXPECT_EQ(reread.meshes[0].transform[3][0], kStartX + 17.0);

    // Reopened, the plan is as saved and unmodified; quitting does not ask.
    ViewerProcess again(plan, folder + "/state2.json");
    nlohmann::json reopened = again.state();
    ASSERT_FALSE(reopened.empty()) << again.log();
    EXPECT_DOUBLE_EQ(translation(reopened).x, kStartX + 17.0);
    EXPECT_FALSE(reopened["modified"]);
    again.key("ctrl+q");
    EXPECT_EQ(again.waitForExit(), 0) << again.log();
}

// The window's image region against `dovetail render` of `scene` (its own
// size), off the covered boxes: within 1/255 (the window's framebuffer holds
// 8 bits per channel).
void expectImageIsRenderOf(const nlohmann::json& state, const std::string& shot, const std::string& scene,
                           const std::string& folder) {
    const std::string reference = folder + "/render.pfm";
    ASSERT_TRUE(state["quality"]["full"]);
    ASSERT_EQ(std::system((std::string(DOVETAIL_BINARY) + " render " + scene + " -o " + reference + " >/dev/null").c_str()), 0);
    Image window = readImage(shot), rendered = readImage(reference);
    const int left = state["image"]["x"], top = state["image"]["y"];
    ASSERT_EQ(state["image"]["width"], rendered.width);
    ASSERT_EQ(state["image"]["height"], rendered.height);
    auto covered = [&](int x, int y) {
        for (const nlohmann::json& box : state["covered"])
            if (x + 0.5 >= box[0].get<double>() && x + 0.5 < box[2].get<double>() && y + 0.5 >= box[1].get<double>() &&
                y + 0.5 < box[3].get<double>())
                return true;
        return false;
    };
    size_t compared = 0, over = 0;
    double worst = 0.0, darkest = 1.0, brightest = 0.0;
    for (int y = 0; y < rendered.height; ++y)
        for (int x = 0; x < rendered.width; ++x) {
            if (covered(left + x, top + y)) continue;
            ++compared;
            const glm::vec4 a = window.at(left + x, top + y), b = rendered.at(x, y);
            for (int c = 0; c < 3; ++c) {
                double error = std::abs(double(a[c]) - std::clamp(double(b[c]), 0.0, 1.0));
                worst = std::max(worst, error);
                over += error > 1.0 / 255.0 + 1e-6;
            }
            darkest = std::min(darkest, double(b.g));
            brightest = std::max(brightest, double(b.g));
        }
    EXPECT_GT(compared, size_t(rendered.width * rendered.height / 2)) << "the overlays cover most of the image";
    EXPECT_GT(brightest - darkest, 0.1) << "a flat image proves nothing";
    EXPECT_EQ(over, 0u) << "worst channel error " << worst * 255.0 << "/255";
}

// The viewer's image region is `dovetail render` of the same scene at the same
// size, wherever no handle or marker covers it.
TEST_F(WindowTest, ImageEqualsRenderCommand) {
    const std::string scene = std::string(DOVETAIL_SOURCE) + "/sample_data/scenes/quad_in_gel.json";
    const std::string shot = folder + "/window.pfm";
    ViewerProcess viewer(scene, folder + "/state.json", shot);
    nlohmann::json state = viewer.state();
    ASSERT_FALSE(state.empty()) << viewer.log();
    expectImageIsRenderOf(state, shot, scene, folder);
}

}  // namespace
}  // namespace dovetail

namespace dovetail {
namespace {

// A volume alone, so its transfer-function editor sits high in the panel;
// noise, so that every point of its transfer function shows in the image.
const char* const kVolumeScene = R"({
  "volumes": [{"name": "gel", "procedural": {"kind": "noise", "dims": [24, 24, 24], "spacing": [3, 3, 3], "value": 1,
                                             "seed": 3, "feature_size": 4},
               "transform": {"translate": [-32, -32, -32]},
               "transfer_function": {"points": [[0, 0, 0, 0, 0], [0.5, 0.8, 0.6, 0.4, 0.04], [1, 1, 1, 1, 0.36]]}}],
  "camera": {"eye": [0, 0, 200], "center": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 30},
  "render": {"width": 400, "height": 600, "slices": 32, "msaa": 1}
})";

nlohmann::json points(const nlohmann::json& state) { return state["volumes"][0]["transfer_function"]["points"]; }

// The editor's canvas as the state gives it: scalar across, sqrt(opacity) up
// (ui/transfer_editing.h), so a cursor pixel maps back in closed form.
struct Canvas {
    double x, y, width, height, low, high;
    explicit Canvas(const nlohmann::json& volume) {
        const nlohmann::json& c = volume.at("canvas");
        x = c["origin"][0], y = c["origin"][1], width = c["size"][0], height = c["size"][1];
        low = c["scalar_low"], high = c["scalar_high"];
    }
    double scalarAt(double px) const { return low + (px - x) / width * (high - low); }
    double opacityAt(double py) const {
        double up = std::clamp(1.0 - (py - y) / height, 0.0, 1.0);
        return up * up;
    }
};

TEST_F(WindowTest, TransferFunctionPointsDraggedAddedDeletedAndUndone) {
    const std::string plan = folder + "/volume.json";
    std::ofstream(plan) << kVolumeScene;
    ViewerProcess viewer(plan, folder + "/state.json", folder + "/window.pfm");
    nlohmann::json opened = viewer.state();
    ASSERT_FALSE(opened.empty()) << viewer.log();
    ASSERT_TRUE(opened["volumes"][0].contains("canvas")) << "the editor is not on screen";
    const nlohmann::json original = points(opened);
    const Canvas canvas(opened["volumes"][0]);
    EXPECT_EQ(canvas.low, 0.0);  // the noise lies inside the points' span, which sets the canvas
    EXPECT_EQ(canvas.high, 1.0);

    // Drag the middle point up 40 pixels: its opacity is the canvas's at the cursor.
    const double px = std::round(opened["volumes"][0]["points"][1][0].get<double>());
    const double py = std::round(opened["volumes"][0]["points"][1][1].get<double>());
    viewer.drag(px, py, px, py - 40);
    nlohmann::json dragged = viewer.state();
    ASSERT_EQ(points(dragged).size(), 3u);
    // The point is where the pointer is on the canvas as drawn when the drag
    // ended (the panel's layout may change on the first edit, e.g. its scroll
    // bar). ImGui keeps positions in float: 1e-6 of the canvas's span.
    const Canvas draggedCanvas(dragged["volumes"][0]);
    EXPECT_NEAR(points(dragged)[1][0].get<double>(), draggedCanvas.scalarAt(px), 1e-6);
    EXPECT_NEAR(points(dragged)[1][4].get<double>(), draggedCanvas.opacityAt(py - 40), 1e-6);
    EXPECT_GT(points(dragged)[1][4].get<double>(), 0.04 + 0.05) << "up is more opaque";
    EXPECT_EQ(dragged["undo_count"], 1) << "a point drag is one undo step";

    // A double-click on the curve's empty stretch adds a point there, the curve unchanged.
    const double addX = std::round(draggedCanvas.x + 0.75 * draggedCanvas.width),
                 addY = std::round(draggedCanvas.y + draggedCanvas.height - 5);
    viewer.moveTo(addX, addY);
    // One xdotool run, so the two clicks fall within ImGui's 0.3 s double-click time.
    viewer.xdotool("mousedown 1 sleep 0.05 mouseup 1 sleep 0.05 mousedown 1 sleep 0.05 mouseup 1");
    nlohmann::json added = viewer.state();
    ASSERT_EQ(points(added).size(), 4u);
    EXPECT_NEAR(points(added)[2][0].get<double>(), Canvas(added["volumes"][0]).scalarAt(addX), 1e-6);
    EXPECT_EQ(added["undo_count"], 2);

    // A right-click on it deletes it.
    viewer.moveTo(added["volumes"][0]["points"][2][0].get<double>(), added["volumes"][0]["points"][2][1].get<double>());
    viewer.xdotool("mousedown 3");
    viewer.xdotool("sleep 0.15");
    viewer.xdotool("mouseup 3");
    nlohmann::json deleted = viewer.state();
    EXPECT_EQ(points(deleted), points(dragged));
    EXPECT_EQ(deleted["undo_count"], 3);

    // Saved and rendered anew, the plan is the picture the viewer shows after
    // its edits (the renderer updated from the change reports alone).
    viewer.key("ctrl+s");
    viewer.moveTo(700, 20);  // the canvas's tooltip would cover part of the image
    nlohmann::json saved = viewer.state();
    EXPECT_FALSE(saved["modified"]);
    expectImageIsRenderOf(saved, folder + "/window.pfm", plan, folder);

    for (int i = 0; i < 3; ++i) viewer.key("ctrl+z");
    nlohmann::json undone = viewer.state();
    EXPECT_EQ(points(undone), original);
    EXPECT_TRUE(undone["modified"]) << "undone past the saved plan";
    viewer.key("ctrl+q");
    EXPECT_TRUE(viewer.state()["asking_to_save"]);
    viewer.key("Return");
    EXPECT_EQ(viewer.waitForExit(), 0) << viewer.log();
}

}  // namespace
}  // namespace dovetail

namespace dovetail {
namespace {

// A scene that cannot be read: the window stays open and says why, naming the
// file and the field; the program goes on until the user quits.
std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

// `view --record`: what the user does in the window (a drag, Ctrl+S, a
// standard view) is a session that `dovetail replay` brings to the window's
// final state.
TEST_F(WindowTest, RecordedWindowSessionReplaysToTheWindowsState) {
    const std::string plan = writeScene(folder, kPlanScene);
    const std::string session = folder + "/recorded.jsonl";
    ViewerProcess viewer(plan, folder + "/state.json", "", {"--record", session});
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    nlohmann::json opened = viewer.state();
    ASSERT_FALSE(opened.empty()) << viewer.log();
    Pixel grip = arrowGrip(opened);
    viewer.drag(grip.x, grip.y, grip.x + kDragPixels, grip.y);
    // Ctrl+S while recording: the plan over the very file the session starts
    // from (a new user's trial; format 1 sessions were then refused).
    const std::string before = readText(plan);
    viewer.key("ctrl+s");
    ASSERT_FALSE(viewer.state()["modified"]) << viewer.log();
    ASSERT_NE(readText(plan), before) << "the save changed nothing: the test would prove nothing";
    viewer.key("3");  // a standard view: a camera event
    nlohmann::json final = viewer.state();
    ASSERT_FALSE(final.empty()) << viewer.log();
    EXPECT_DOUBLE_EQ(translation(final).x, kStartX + 16.0);
    EXPECT_NE(final["camera"], opened["camera"]) << "the key changed no view";

    // Each line is flushed as it happens: readable while the viewer runs.
    std::ifstream in(session);
    std::vector<nlohmann::json> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
    ASSERT_GE(lines.size(), 3u);
    EXPECT_EQ(lines[0]["dovetail_session"], 2);
    EXPECT_TRUE(lines[0]["scene_json"].is_object()) << "the scene as recording started";
    EXPECT_EQ(lines[0]["scene"], "plan.json");
    bool moved = false, viewed = false;
    for (size_t i = 1; i < lines.size(); ++i) {
        moved |= lines[i].value("mesh", "") == "plate" && lines[i].contains("transform");
        viewed |= lines[i].contains("camera");
    }
    EXPECT_TRUE(moved && viewed);

    const std::string replayedPlan = folder + "/replayed.json";
    std::string command = std::string(DOVETAIL_BINARY) + " replay " + session + " -o " + folder +
                          "/frames --every-event --width 64 --height 64 --save-plan " + replayedPlan + " 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    Scene replayed = loadSceneFile(replayedPlan);
    ASSERT_EQ(replayed.meshes.size(), 1u);
    EXPECT_EQ(transformJson(replayed.meshes[0].transform), final["transform"]);
    EXPECT_EQ(cameraJson(replayed.camera), final["camera"]);
}

TEST_F(WindowTest, ABadSceneIsReportedInTheWindow) {
    const std::string bad = folder + "/bad.json";
    std::ofstream(bad) << R"({"meshes": [{"name": "plate", "procedural": {"kind": "teapot"}}]})";
    ViewerProcess viewer(bad, folder + "/state.json");
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    nlohmann::json state = viewer.state();
    ASSERT_FALSE(state.empty()) << viewer.log();
    EXPECT_FALSE(state["loaded"]);
    ASSERT_EQ(state["errors"].size(), 1u);
    const std::string error = state["errors"][0];
    EXPECT_NE(error.find("bad.json"), std::string::npos) << error;
    EXPECT_NE(error.find("kind"), std::string::npos) << error;
    EXPECT_NE(error.find("teapot"), std::string::npos) << error;
    EXPECT_TRUE(viewer.running());
    viewer.key("Return");  // OK
    EXPECT_TRUE(viewer.state()["errors"].empty());
    viewer.key("ctrl+q");
    EXPECT_EQ(viewer.waitForExit(), 0) << viewer.log();
}

}  // namespace
}  // namespace dovetail

namespace dovetail {
namespace {

// The standard views from the keys and the marker's letters, on the patient
// frame of a volume placed as read (LPS: +x the patient's left, +y
// posterior, +z superior; the volume's transform is the identity here).
TEST_F(WindowTest, StandardViewKeysAndTheOrientationMarker) {
    const std::string scene = folder + "/head.json";
    std::ofstream(scene) << R"({
      "volumes": [{"name": "head", "procedural": {"kind": "sphere", "dims": [16, 16, 16], "spacing": [4, 4, 4], "value": 1},
                   "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.05]]}}],
      "camera": {"eye": [30, 200, 30], "center": [30, 30, 30], "up": [0, 0, 1], "fov_deg": 30},
      "render": {"width": 400, "height": 400, "slices": 32, "msaa": 1}})";
    ViewerProcess viewer(scene, folder + "/state.json");
    ASSERT_FALSE(viewer.state().empty()) << viewer.log();
    auto letter = [](const nlohmann::json& state, const char* name) {
        const nlohmann::json& at = state["marker"]["letters"][name]["at"];
        return Pixel{at[0].get<double>() - state["marker"]["centre"][0].get<double>(),
                     at[1].get<double>() - state["marker"]["centre"][1].get<double>()};
    };
    // 1: anterior. The camera stands in front of the face (-y) looking +y, superior up,
    // and the patient's left is on the image's right, as radiology shows a coronal image.
    viewer.key("1");
    nlohmann::json anterior = viewer.state();
    const nlohmann::json& eye = anterior["camera"]["eye"];
    const nlohmann::json& centre = anterior["camera"]["center"];
    EXPECT_LT(eye[1].get<double>(), centre[1].get<double>());
    EXPECT_GT(letter(anterior, "L").x, 30.0);
    EXPECT_LT(letter(anterior, "R").x, -30.0);
    EXPECT_LT(letter(anterior, "S").y, -30.0);  // up on screen
    EXPECT_TRUE(anterior["marker"]["letters"]["A"]["toward_viewer"]);
    EXPECT_FALSE(anterior["modified"]) << "a view is not an edit of the plan";
    // 5: superior. From above the head, anterior up, the patient's left on the image's left.
    viewer.key("5");
    nlohmann::json superior = viewer.state();
    EXPECT_GT(superior["camera"]["eye"][2].get<double>(), superior["camera"]["center"][2].get<double>());
    EXPECT_LT(letter(superior, "A").y, -30.0);
    EXPECT_LT(letter(superior, "L").x, -30.0);
    EXPECT_TRUE(superior["marker"]["letters"]["S"]["toward_viewer"]);
    viewer.key("ctrl+q");
    EXPECT_EQ(viewer.waitForExit(), 0) << viewer.log();
}

}  // namespace
}  // namespace dovetail
