// `dovetail view --replay`: the window plays a session to its end and shows
// what `dovetail replay` renders for its last frame (poses, camera, pixels);
// paused midway, a drag takes over, Record / Stop in the panel write a
// session that `dovetail replay` brings to the window's final state.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "io/image_file.h"
#include "io/scene_file.h"
#include "io/scene_values.h"
#include "io/session_file.h"
#include "tests/ui/window_driver.h"

namespace dovetail {
namespace {

using test::ViewerProcess;
using test::VirtualDisplay;

// The plate faces a camera on +z, 200 mm away, inside a translucent gel; at
// 0.27 mm a pixel it spans 220 pixels, more than the handles cover.
const char* const kScene = R"({
  "volumes": [{"name": "gel", "procedural": {"kind": "box", "dims": [16, 16, 16], "spacing": [4, 4, 4], "value": 1},
               "transform": {"translate": [-32, -32, -32]},
               "transfer_function": {"points": [[0, 0.2, 0.5, 1.0, 0.01], [1, 0.2, 0.5, 1.0, 0.01]]}}],
  "meshes": [{"name": "plate", "procedural": {"kind": "box", "size": [60, 40, 4]},
              "transform": {"translate": [5, 0, 0]}, "color": [1.0, 0.7, 0.2, 0.6]}],
  "camera": {"eye": [0, 0, 200], "center": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 30},
  "render": {"width": 400, "height": 400, "slices": 32, "msaa": 1}
})";

// 2 s at 10 events a second: the plate slides 1 mm a tick to the left and
// turns about z; the camera swings round it; the gel fades at 1 s.
void writeSession(const std::string& path, const std::string& scenePath) {
    std::ofstream out(path);
    out << R"({"dovetail_session": 1, "scene": "scene.json", "scene_sha256": ")" << fileSha256(scenePath) << "\"}\n";
    for (int tick = 0; tick <= 20; ++tick) {
        const double t = tick / 10.0, angle = tick * 0.02, c = std::cos(angle), s = std::sin(angle);
        char line[512];
        std::snprintf(line, sizeof line,
                      R"({"t": %.1f, "mesh": "plate", "transform": [%.17g, %.17g, 0, %d, %.17g, %.17g, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]})",
                      t, c, -s, 5 - tick, s, c);
        out << line << "\n";
        std::snprintf(line, sizeof line,
                      R"({"t": %.1f, "camera": {"eye": [%.17g, 0, %.17g], "center": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 30}})",
                      t, 200 * std::sin(tick * 0.015), 200 * std::cos(tick * 0.015));
        out << line << "\n";
        if (tick == 10) out << R"({"t": 1.0, "volume": "gel", "opacity_scale": 0.5})" << "\n";
    }
}

std::vector<nlohmann::json> lines(const std::string& path) {
    std::ifstream in(path);
    std::vector<nlohmann::json> parsed;
    for (std::string line; std::getline(in, line);) parsed.push_back(nlohmann::json::parse(line));
    return parsed;
}

struct Pixel {
    double x, y;
};
Pixel pixelOf(const nlohmann::json& point) { return {point[0].get<double>(), point[1].get<double>()}; }
Pixel centre(const nlohmann::json& box) {
    return {(box[0].get<double>() + box[2].get<double>()) / 2, (box[1].get<double>() + box[3].get<double>()) / 2};
}

// On the x arrow's shaft, 50 pixels out from the pivot (window_test.cpp's grip).
Pixel arrowGrip(const nlohmann::json& state) {
    const nlohmann::json& arrow = state["handles"]["arrows"][0];
    Pixel start = pixelOf(arrow["start"]), tip = pixelOf(arrow["tip"]);
    double length = std::hypot(tip.x - start.x, tip.y - start.y);
    Pixel pivot = pixelOf(state["handles"]["pivot"]);
    return {pivot.x + 50.0 * (tip.x - start.x) / length, pivot.y + 50.0 * (tip.y - start.y) / length};
}

// A press held over a frame (ImGui reads the button's state once a frame).
void click(const ViewerProcess& viewer, const Pixel& at) {
    viewer.moveTo(at.x, at.y);
    viewer.xdotool("mousedown 1");
    viewer.xdotool("sleep 0.15");
    viewer.xdotool("mouseup 1");
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
}

// Runs `dovetail replay SESSION --every-event` to PFM frames and the plan at its end.
struct Replayed {
    Scene plan;
    Image lastFrame;
};
Replayed replayHeadless(const std::string& session, const std::string& folder, const std::string& name) {
    const std::string frames = folder + "/" + name, plan = folder + "/" + name + ".json";
    const std::string command = std::string(DOVETAIL_BINARY) + " replay " + session + " -o " + frames +
                                " --every-event --format pfm --save-plan " + plan + " 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    size_t count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(frames)) count += entry.path().extension() == ".pfm";
    char last[64];
    std::snprintf(last, sizeof last, "/frame_%06zu.pfm", count - 1);
    return {loadSceneFile(plan), readImage(frames + last)};
}

// The window's image area against `frame`, wherever no overlay covers it
// (the state's "covered" boxes). The window's framebuffer holds 8 bits a
// channel: the presented frame is rounded, so within 1/255 of the float frame
// (the same bound as window_test.cpp's ImageEqualsRenderCommand).
void expectWindowShows(const nlohmann::json& state, const std::string& shot, const Image& frame) {
    ASSERT_TRUE(state["quality"]["full"]);
    Image window = readImage(shot);
    const int left = state["image"]["x"], top = state["image"]["y"];
    ASSERT_EQ(state["image"]["width"], frame.width);
    ASSERT_EQ(state["image"]["height"], frame.height);
    auto covered = [&](int x, int y) {
        for (const nlohmann::json& box : state["covered"])
            if (x + 0.5 >= box[0].get<double>() && x + 0.5 < box[2].get<double>() && y + 0.5 >= box[1].get<double>() &&
                y + 0.5 < box[3].get<double>())
                return true;
        return false;
    };
    size_t compared = 0, over = 0;
    double worst = 0.0, darkest = 1.0, brightest = 0.0;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            if (covered(left + x, top + y)) continue;
            ++compared;
            const glm::vec4 a = window.at(left + x, top + y), b = frame.at(x, y);
            for (int c = 0; c < 3; ++c) {
                double error = std::abs(double(a[c]) - std::clamp(double(b[c]), 0.0, 1.0));
                worst = std::max(worst, error);
                over += error > 1.0 / 255.0 + 1e-6;
            }
            darkest = std::min(darkest, double(b.g));
            brightest = std::max(brightest, double(b.g));
        }
    EXPECT_GT(compared, size_t(frame.width * frame.height / 2)) << "the overlays cover most of the image";
    EXPECT_GT(brightest - darkest, 0.1) << "a flat image proves nothing";
    EXPECT_EQ(over, 0u) << "worst channel error " << worst * 255.0 << "/255";
}

// The poses of every mesh and the camera: the window's state against a plan.
void expectStateIs(const nlohmann::json& state, const Scene& plan) {
    ASSERT_EQ(state["session"]["meshes"].size(), plan.meshes.size());
    for (size_t i = 0; i < plan.meshes.size(); ++i) {
        EXPECT_EQ(state["session"]["meshes"][i]["name"], plan.meshes[i].name);
        EXPECT_EQ(state["session"]["meshes"][i]["transform"], transformJson(plan.meshes[i].transform));
    }
    EXPECT_EQ(state["camera"], cameraJson(plan.camera));
}

class ReplayWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(display.ok()) << "no Xvfb";
        folder = test::makeTemporaryFolder("dovetail-replay-window");
        ASSERT_FALSE(folder.empty());
        scene = folder + "/scene.json";
        std::ofstream(scene) << kScene;
        session = folder + "/session.jsonl";
        writeSession(session, scene);
    }
    void TearDown() override { std::filesystem::remove_all(folder); }
    VirtualDisplay display;
    std::string folder, scene, session;
};

TEST_F(ReplayWindowTest, PlayedToItsEndTheWindowShowsReplaysLastFrame) {
    const std::string shot = folder + "/window.pfm";
    ViewerProcess viewer(scene, folder + "/state.json", shot, {"--replay", session});
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    nlohmann::json opened = viewer.state();
    ASSERT_FALSE(opened.empty()) << viewer.log();
    ASSERT_TRUE(opened["session"].contains("replay")) << viewer.log();
    EXPECT_EQ(opened["session"]["replay"]["events"], 43);
    EXPECT_EQ(opened["session"]["replay"]["applied"], 2) << "time 0 shows the events of t = 0";
    viewer.key("bracketright bracketright");  // 4x
    viewer.key("space");
    nlohmann::json played;
    for (int tries = 0; tries < 20; ++tries) {  // the state waits for a full-quality frame
        played = viewer.state();
        ASSERT_FALSE(played.empty()) << viewer.log();
        if (!played["session"]["replay"]["playing"]) break;
    }
    EXPECT_EQ(played["session"]["replay"]["speed"], 4.0);
    EXPECT_EQ(played["session"]["replay"]["time"], 2.0);
    EXPECT_EQ(played["session"]["replay"]["applied"], 43);
    EXPECT_FALSE(played["session"]["replay"]["taken_over"]);
    Replayed replayed = replayHeadless(session, folder, "frames");
    EXPECT_EQ(replayed.plan.meshes[0].transform[3].x, 5.0 - 20.0) << "the session's last pose";
    expectStateIs(played, replayed.plan);
    expectWindowShows(played, shot, replayed.lastFrame);
}

// A session carrying its starting scene (format 2) whose scene file was then
// saved over (Ctrl+S while recording): the window replays from the copy,
// not from the file; its last frame is `dovetail replay`'s (which reads the
// copy too), and the file's other colours would show in every pixel of the plate.
TEST_F(ReplayWindowTest, ASceneSavedOverSinceRecordingReplaysFromTheSessionsCopy) {
    std::vector<nlohmann::json> recorded = lines(session);
    SessionHeader header{"scene.json", fileSha256(scene), "", nlohmann::json::parse(kScene)};
    std::string text = sessionHeaderLine(header);
    for (size_t i = 1; i < recorded.size(); ++i) text += recorded[i].dump() + "\n";
    std::ofstream(session) << text;
    nlohmann::json savedOver = nlohmann::json::parse(kScene);
    savedOver["meshes"][0]["color"] = {0.1, 0.3, 1.0, 0.9};
    savedOver["volumes"][0]["transfer_function"]["points"] = {{0, 0.9, 0.1, 0.1, 0.03}, {1, 0.9, 0.1, 0.1, 0.03}};
    std::ofstream(scene) << savedOver.dump(2);
    const std::string shot = folder + "/window.pfm";
    ViewerProcess viewer(scene, folder + "/state.json", shot, {"--replay", session});
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    ASSERT_FALSE(viewer.state().empty()) << viewer.log();
    viewer.key("bracketright bracketright");  // 4x
    viewer.key("space");
    nlohmann::json played;
    for (int tries = 0; tries < 20; ++tries) {
        played = viewer.state();
        ASSERT_FALSE(played.empty()) << viewer.log();
        if (!played["session"]["replay"]["playing"]) break;
    }
    EXPECT_EQ(played["session"]["replay"]["applied"], 43);
    Replayed replayed = replayHeadless(session, folder, "frames");
    expectStateIs(played, replayed.plan);
    expectWindowShows(played, shot, replayed.lastFrame);
}

TEST_F(ReplayWindowTest, TakenOverMidwayAndRecordedTheNewSessionReplaysToTheWindow) {
    ViewerProcess viewer(scene, folder + "/state.json", "", {"--replay", session});
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    ASSERT_FALSE(viewer.state().empty()) << viewer.log();
    viewer.key("bracketleft bracketleft");  // 0.25x: 8 s of wall clock for the 2 s
    viewer.key("space");
    std::this_thread::sleep_for(std::chrono::seconds(3));
    viewer.key("space");
    nlohmann::json paused = viewer.state();
    ASSERT_FALSE(paused.empty()) << viewer.log();
    const double pausedAt = paused["session"]["replay"]["time"];
    EXPECT_FALSE(paused["session"]["replay"]["playing"]);
    EXPECT_GT(pausedAt, 0.0);
    EXPECT_LT(pausedAt, 2.0) << "paused before the end";
    const int applied = paused["session"]["replay"]["applied"];

    // A drag of the plate's x arrow: the user takes over.
    Pixel grip = arrowGrip(paused);
    viewer.drag(grip.x, grip.y, grip.x + 60, grip.y);
    nlohmann::json dragged = viewer.state();
    EXPECT_TRUE(dragged["session"]["replay"]["taken_over"]);
    EXPECT_EQ(dragged["session"]["replay"]["time"], pausedAt) << "the drag paused the timeline";
    EXPECT_NE(dragged["session"]["meshes"][0]["transform"], paused["session"]["meshes"][0]["transform"]);
    EXPECT_EQ(dragged["undo_count"].get<int>(), paused["undo_count"].get<int>() + 1) << "one undoable drag";

    // Record, an edit while recording (a standard view), Stop.
    ASSERT_TRUE(dragged["session"]["buttons"].contains("record"));
    const std::string continued = dragged["session"]["path_field"];
    EXPECT_EQ(continued, folder + "/session.continued.jsonl");
    click(viewer, centre(dragged["session"]["buttons"]["record"]));
    nlohmann::json recording = viewer.state();
    EXPECT_EQ(recording["session"]["recording"], continued) << viewer.log();
    viewer.key("3");
    nlohmann::json viewed = viewer.state();
    EXPECT_NE(viewed["camera"], recording["camera"]) << "the key changed no view";
    ASSERT_TRUE(viewed["session"]["buttons"].contains("stop"));
    click(viewer, centre(viewed["session"]["buttons"]["stop"]));
    nlohmann::json stopped = viewer.state();
    EXPECT_EQ(stopped["session"]["recording"], "");
    EXPECT_EQ(stopped["session"]["last_recorded"], continued);

    // The rule (docs/session-format.md): the same scene, the replayed events first.
    std::vector<nlohmann::json> original = lines(session), written = lines(continued);
    ASSERT_GT(written.size(), size_t(applied) + 1);
    EXPECT_EQ(written[0]["scene"], "scene.json");
    EXPECT_EQ(written[0]["scene_sha256"], original[0]["scene_sha256"]);
    for (int i = 1; i <= applied; ++i) EXPECT_EQ(written[i], original[i]) << "line " << i + 1;
    Replayed replayed = replayHeadless(continued, folder, "continued");
    expectStateIs(stopped, replayed.plan);
}

}  // namespace
}  // namespace dovetail
