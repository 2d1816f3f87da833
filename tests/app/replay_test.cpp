// `dovetail replay` as a user meets it: frames bit-identical run after run and
// equal to `dovetail render` of the plan saved at each frame's state; a
// cut-short last line skipped with a warning; bad lines, unknown objects and
// a changed scene refused with exit 2 and nothing written; the video, the
// per-frame CSV and the plot.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "tests/app/run_dovetail.h"
#include <opencv2/videoio.hpp>

#include "edit/clearance_setups_command.h"
#include "edit/document.h"
#include "edit/plan_commands.h"
#include "edit/scalpel_depth_command.h"
#include "edit/scalpel_path_command.h"
#include "edit/scene_commands.h"
#include "edit/session_recorder.h"
#include "io/plan_file.h"
#include "io/scene_file.h"
#include "io/session_file.h"
#include "scene/transform.h"

namespace fs = std::filesystem;

namespace {

using Result = dovetail::test::CommandResult;
using dovetail::test::runDovetail;

std::string readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// A sphere of gel and two translucent meshes, 32 x 32 pixels, 16 slices.
const char* kScene = R"({
  "volumes": [{"name": "gel", "procedural": {"kind": "sphere", "dims": [16, 16, 16], "value": 1},
               "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 0.5, 0.2, 0.2]]}}],
  "meshes": [{"name": "plate", "triangles": [[0, 0, 8], [16, 0, 8], [16, 16, 8]], "color": [0, 1, 0, 0.5]},
             {"name": "pin", "procedural": {"kind": "box", "size": [3, 3, 12]}, "color": [1, 0.8, 0.2, 0.6],
              "transform": [1, 0, 0, 8, 0, 1, 0, 8, 0, 0, 1, 8, 0, 0, 0, 1]}],
  "camera": {"eye": [8, 8, 60], "center": [8, 8, 8], "fov_deg": 30},
  "render": {"width": 32, "height": 32, "slices": 16}
})";

// One event of every kind the renderer must hear of: the camera, a pose, a
// colour, a transfer function with as many points (new uniforms) and with
// more (new shaders), a volume's opacity, a mesh hidden, a mesh made opaque
// (drawn in another pass), the slice count.
const std::vector<std::string> kEvents = {
    R"({"t": 0.1, "camera": {"eye": [30, 12, 52], "center": [8, 8, 8], "fov_deg": 30}})",
    R"({"t": 0.2, "mesh": "pin", "transform": [0.8, -0.6, 0, 9, 0.6, 0.8, 0, 7, 0, 0, 1, 6, 0, 0, 0, 1]})",
    R"({"t": 0.2, "mesh": "plate", "color": [0.2, 0.4, 1, 0.7]})",
    R"({"t": 0.35, "volume": "gel", "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 0.2, 1, 0.5, 0.4]]}})",
    R"({"t": 0.5, "volume": "gel", "transfer_function": {"points": [[0, 0, 0, 0, 0], [0.5, 1, 0.1, 0.1, 0.05], [1, 0.2, 1, 0.5, 0.4]]}})",
    R"({"t": 0.6, "volume": "gel", "opacity_scale": 0.5})",
    R"({"t": 0.7, "mesh": "plate", "visible": false})",
    R"({"t": 0.75, "mesh": "pin", "color": [1, 0.8, 0.2, 1]})",
    R"({"t": 0.8, "render": {"slices": 24}})",
};

class Replay : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = fs::temp_directory_path() / ("dovetail_replay_" + std::to_string(::getpid()) + "_" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(folder_);
        fs::create_directories(folder_ / "scenes");
        fs::create_directories(folder_ / "sessions");
        writeText(folder_ / "scenes" / "scene.json", kScene);
    }
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(folder_);
    }
    // The session file, its scene named relative to it.
    fs::path session(const std::vector<std::string>& events, const std::string& tail = "") {
        std::string text = dovetail::sessionHeaderLine(
            {"../scenes/scene.json", dovetail::fileSha256((folder_ / "scenes" / "scene.json").string()), ""});
        for (const std::string& event : events) text += event + "\n";
        fs::path path = folder_ / "sessions" / "s.jsonl";
        writeText(path, text + tail);
        return path;
    }
    std::vector<fs::path> framesIn(const fs::path& folder) {
        std::vector<fs::path> frames;
        for (const auto& entry : fs::directory_iterator(folder)) frames.push_back(entry.path());
        std::sort(frames.begin(), frames.end());
        return frames;
    }
    // Nothing but the inputs: no output folder, no temporary, no file beside them.
    void expectNothingWritten() {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(folder_)) names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        EXPECT_EQ(names, (std::vector<std::string>{"scenes", "sessions"}));
        EXPECT_EQ(std::distance(fs::directory_iterator(folder_ / "sessions"), fs::directory_iterator()), 1);
    }
    fs::path folder_;
};

TEST_F(Replay, FramesAreBitIdenticalRunAfterRun) {
    fs::path s = session(kEvents);
    ASSERT_EQ(runDovetail("replay " + s.string() + " -o " + (folder_ / "a").string() + " --fps 10").code, 0);
    Result second = runDovetail("replay " + s.string() + " -o " + (folder_ / "b").string() + " --fps 10");
    ASSERT_EQ(second.code, 0) << second.output;
    std::vector<fs::path> a = framesIn(folder_ / "a"), b = framesIn(folder_ / "b");
    // Samples at 0, 0.1, ..., 0.8: the first at or after the last event (0.8).
    ASSERT_EQ(a.size(), 9u);
    ASSERT_EQ(b.size(), a.size());
    for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].filename(), b[i].filename());
        EXPECT_TRUE(readBytes(a[i]) == readBytes(b[i])) << a[i].filename();
    }
    EXPECT_EQ(a[0].filename(), "frame_000000.png");
}

TEST_F(Replay, EachFrameEqualsRenderOfThePlanSavedAtItsState) {
    fs::path s = session(kEvents);
    Result all = runDovetail("replay " + s.string() + " -o " + (folder_ / "all").string() + " --every-event");
    ASSERT_EQ(all.code, 0) << all.output;
    std::vector<fs::path> frames = framesIn(folder_ / "all");
    ASSERT_EQ(frames.size(), kEvents.size());
    // Frame k shows events 0..k; events 1 and 2 share t = 0.2, so a cut at 0.2 is frame 2. The cuts
    // after each way the renderer is updated: per frame (camera, pose, colour), new uniforms (a
    // transfer function), new shaders (one with more points), a mesh turned opaque, and the end.
    const std::vector<std::pair<std::string, size_t>> cuts = {{"0.2", 2}, {"0.35", 3}, {"0.5", 4}, {"0.75", 7},
                                                               {"0.8", 8}};
    for (const auto& [until, frame] : cuts) {
        fs::path cut = folder_ / ("cut_" + until), plan = folder_ / ("plan_" + until + ".json");
        Result replayed = runDovetail("replay " + s.string() + " -o " + cut.string() + " --every-event --until " + until +
                              " --save-plan " + plan.string());
        ASSERT_EQ(replayed.code, 0) << replayed.output;
        fs::path rendered = folder_ / ("render_" + until + ".png");
        Result render = runDovetail("render " + plan.string() + " -o " + rendered.string());
        ASSERT_EQ(render.code, 0) << render.output;
        EXPECT_TRUE(readBytes(rendered) == readBytes(frames[frame])) << "the state at t = " << until;
        EXPECT_TRUE(readBytes(framesIn(cut).back()) == readBytes(frames[frame])) << "the cut at t = " << until;
    }
    // Not vacuous: the camera, the pose, the colour, both transfer functions and the opaque pin show.
    for (size_t frame : {1u, 2u, 3u, 4u, 7u})
        EXPECT_FALSE(readBytes(frames[frame]) == readBytes(frames[frame - 1])) << "frame " << frame;
}

TEST_F(Replay, ACutShortLastLineIsSkippedWithAWarning) {
    fs::path s = session({kEvents[0], kEvents[1]}, R"({"t": 0.9, "mesh": "pin", "vis)");
    Result r = runDovetail("replay " + s.string() + " -o " + (folder_ / "out").string() + " --every-event");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("warning: " + s.string() + ": line 4: the last line is cut short"), std::string::npos)
        << r.output;
    EXPECT_EQ(framesIn(folder_ / "out").size(), 2u);
}

TEST_F(Replay, AMalformedLineExitsTwoNamingItAndWritesNothing) {
    fs::path s = session({kEvents[0], R"({"t": 0.2, "mesh": "pin", "vis)", kEvents[3]});
    Result r = runDovetail("replay " + s.string() + " -o " + (folder_ / "out").string() + " --video " +
                   (folder_ / "v.mp4").string() + " --stats " + (folder_ / "f.csv").string() + " --save-plan " +
                   (folder_ / "p.json").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find(s.string() + ": line 3: not a JSON object"), std::string::npos) << r.output;
    expectNothingWritten();
}

TEST_F(Replay, AnUnknownObjectExitsTwoNamingItsLine) {
    fs::path s = session({kEvents[0], kEvents[1], R"({"t": 0.4, "mesh": "scalpel", "visible": false})"});
    Result r = runDovetail("replay " + s.string() + " -o " + (folder_ / "out").string() + " --save-plan " +
                   (folder_ / "p.json").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find(s.string() + ": line 4: mesh: no mesh named 'scalpel' (the scene has 'plate', 'pin')"),
              std::string::npos)
        << r.output;
    expectNothingWritten();
}

TEST_F(Replay, AChangedSceneIsRefusedUnlessForced) {
    fs::path s = session({kEvents[0]});
    std::string changed = kScene;
    changed.replace(changed.find("\"slices\": 16"), 12, "\"slices\": 17");
    writeText(folder_ / "scenes" / "scene.json", changed);
    Result refused = runDovetail("replay " + s.string() + " -o " + (folder_ / "out").string());
    EXPECT_EQ(refused.code, 2);
    EXPECT_NE(refused.output.find(s.string() + ": line 1: scene_sha256: the scene file"), std::string::npos)
        << refused.output;
    EXPECT_NE(refused.output.find("is not the one recorded"), std::string::npos) << refused.output;
    expectNothingWritten();
    Result forced = runDovetail("replay " + s.string() + " -o " + (folder_ / "out").string() + " --force");
    EXPECT_EQ(forced.code, 0) << forced.output;
    EXPECT_NE(forced.output.find("warning:"), std::string::npos) << forced.output;
    EXPECT_TRUE(fs::exists(folder_ / "out" / "frame_000000.png"));
}

TEST_F(Replay, AnExistingOutputFolderWithFilesIsRefused) {
    fs::path s = session({kEvents[0]});
    fs::create_directories(folder_ / "out");
    writeText(folder_ / "out" / "keep.txt", "mine");
    Result r = runDovetail("replay " + s.string() + " -o " + (folder_ / "out").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("already exists"), std::string::npos) << r.output;
    EXPECT_EQ(readBytes(folder_ / "out" / "keep.txt"), "mine");
    // The folder's problem alone, not buried under the usage; a missing folder for -o or --stats likewise.
    EXPECT_EQ(r.output.find("--every-event"), std::string::npos) << r.output;
    for (const std::string& outputs : {" -o " + (folder_ / "missing" / "out").string(),
                                       " -o " + (folder_ / "out2").string() + " --stats " +
                                           (folder_ / "missing" / "frames.csv").string()}) {
        Result missing = runDovetail("replay " + s.string() + outputs);
        EXPECT_EQ(missing.code, 2) << missing.output;
        EXPECT_NE(missing.output.find("the folder " + (folder_ / "missing").string() + " does not exist"),
                  std::string::npos)
            << missing.output;
        EXPECT_EQ(missing.output.find("--every-event"), std::string::npos) << missing.output;
        EXPECT_FALSE(fs::exists(folder_ / "out2"));
    }
}

TEST_F(Replay, WritesAVideoOpenCvReadsBackWithEveryFrame) {
    fs::path s = session(kEvents);
    fs::path video = folder_ / "replay.mp4";
    Result r = runDovetail("replay " + s.string() + " -o " + (folder_ / "out").string() + " --fps 10 --video " + video.string());
    ASSERT_EQ(r.code, 0) << r.output;
    cv::VideoCapture capture(video.string());
    ASSERT_TRUE(capture.isOpened());
    EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_WIDTH), 32);
    EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_HEIGHT), 32);
    int frames = 0;
    cv::Mat frame;
    while (capture.read(frame)) ++frames;
    EXPECT_EQ(frames, 9);
}

TEST_F(Replay, StatsHaveARowPerFrameAndTheErrorEveryNFrames) {
    fs::path s = session(kEvents);
    fs::path csv = folder_ / "frames.csv", plot = folder_ / "frames.png";
    Result r = runDovetail("replay " + s.string() + " -o " + (folder_ / "out").string() +
                   " --every-event --error-vs slab --error-every 3 --stats " + csv.string() + " --plot " + plot.string());
    ASSERT_EQ(r.code, 0) << r.output;
    std::ifstream in(csv);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header,
              "frame,t,frame_ms,bucketing_ms,upload_ms,drawing_ms,triangles_drawn,drawn_ratio,bsp_trees_built,"
              "bsp_build_ms,slabs_sorted,largest_unsorted_bound,fragment_overflow,rmse,max_abs,share_over_1");
    std::vector<std::string> rows;
    for (std::string row; std::getline(in, row);) rows.push_back(row);
    ASSERT_EQ(rows.size(), kEvents.size());
    for (size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(rows[i].substr(0, rows[i].find(',')), std::to_string(i));
        bool measured = rows[i].substr(rows[i].size() - 2) != ",,";
        EXPECT_EQ(measured, i % 3 == 0) << rows[i];
    }
    EXPECT_NE(rows[3].find(",0.35,"), std::string::npos) << rows[3];
    // The plot: a PNG file (its 8-byte signature, ISO/IEC 15948 5.2).
    EXPECT_EQ(readBytes(plot).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

// With MSAA the error is measured as `render --error-vs` measures it: the
// reference at the context's sample positions (it was refused: "the reference
// needs the GL context's sample positions"). With --fps, frame 0 shows t = 0,
// before the first event: the scene itself, so both print the same RMSE (both
// %.6g of the same two images).
TEST_F(Replay, TheErrorWithMsaaIsRenderErrorVsOfTheSameState) {
    fs::path s = session(kEvents);
    fs::path csv = folder_ / "frames.csv";
    Result r = runDovetail("replay " + s.string() + " -o " + (folder_ / "out").string() +
                           " --fps 10 --msaa 4 --error-vs slab --error-every 4 --stats " + csv.string());
    ASSERT_EQ(r.code, 0) << r.output;
    std::ifstream in(csv);
    std::string header, first;
    std::getline(in, header);
    std::getline(in, first);
    const size_t rmseColumn = 13;  // frame, t, ..., fragment_overflow, rmse
    std::string rmse = first;
    for (size_t column = 0; column < rmseColumn; ++column) rmse = rmse.substr(rmse.find(',') + 1);
    rmse = rmse.substr(0, rmse.find(','));
    ASSERT_FALSE(rmse.empty()) << first;
    Result render = runDovetail("render " + (folder_ / "scenes" / "scene.json").string() + " -o " +
                                (folder_ / "scene.png").string() + " --msaa 4 --error-vs slab --json");
    ASSERT_EQ(render.code, 0) << render.output;
    EXPECT_NE(render.output.find("\"rmse\": " + rmse + ","), std::string::npos) << rmse << "\n" << render.output;
}

// The committed sessions name their scenes by the current hash and every event
// reads against them (run sample_data/sessions/make_sessions.py after editing a
// scene). Those on the real studies need sample_data/generated (./run test makes it).
TEST_F(Replay, TheSampleSessionsMatchTheirScenes) {
    fs::path sessions = fs::path(DOVETAIL_SOURCE) / "sample_data" / "sessions";
    int checked = 0;
    for (const auto& entry : fs::directory_iterator(sessions)) {
        if (entry.path().extension() != ".jsonl") continue;
        bool realData = entry.path().filename() != "liquid_in_glass.jsonl";
        if (realData && !fs::exists(fs::path(DOVETAIL_SOURCE) / "sample_data" / "generated" / "cranial_plate.stl")) continue;
        fs::path out = folder_ / entry.path().stem();
        Result r = runDovetail("replay " + entry.path().string() + " -o " + out.string() +
                       " --until 0 --width 8 --height 8 --slices 4 --msaa 1");
        EXPECT_EQ(r.code, 0) << entry.path() << ": " << r.output;
        EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
        ++checked;
    }
    EXPECT_GE(checked, 1);
}

TEST_F(Replay, ARecordedInteractionReplaysToTheFramesOfTheEditedScene) {
    // Recorded through the edit model with a clock stepped by hand, as the viewer records.
    std::string scenePath = (folder_ / "scenes" / "scene.json").string();
    fs::path sessionPath = folder_ / "sessions" / "recorded.jsonl";
    dovetail::Document document(dovetail::loadSceneFile(scenePath));
    const dovetail::Scene& scene = document.scene();
    double now = 0.0;
    {
        dovetail::SessionRecorder recorder(document, sessionPath.string(), scenePath, [&now] { return now; });
        document.beginGesture();
        for (int step = 1; step <= 4; ++step) {
            now = 0.25 * step;
            document.execute(std::make_unique<dovetail::SetMeshPose>(
                scene.meshes[1].id, dovetail::composeTransform({8 + step / 3.0, 8, 8 - step}, {0, 0, 9.0 * step}, {1, 1, 1})));
        }
        document.endGesture();
        now = 1.5;
        dovetail::Camera camera = scene.camera;
        camera.eye = {-20, 15, 50};
        document.execute(std::make_unique<dovetail::SetCamera>(camera));
        now = 1.75;
        document.undo();  // the drag: the pin back where it was
        now = 2.0;
        document.redo();
        now = 2.25;
        document.execute(std::make_unique<dovetail::SetMeshAppearance>(
            scene.meshes[0].id, dovetail::MeshAppearance{{0.9f, 0.2f, 0.6f, 0.45f}, true}));
    }
    fs::path plan = folder_ / "edited.json", replayPlan = folder_ / "replayed.json";
    dovetail::savePlanFile(document.scene(), plan.string());
    Result replayed = runDovetail("replay " + sessionPath.string() + " -o " + (folder_ / "out").string() +
                          " --every-event --save-plan " + replayPlan.string());
    ASSERT_EQ(replayed.code, 0) << replayed.output;
    // The final state equal (as written: every saved field, doubles exact) and its frame equal.
    EXPECT_EQ(readBytes(replayPlan), readBytes(plan));
    Result render = runDovetail("render " + plan.string() + " -o " + (folder_ / "edited.png").string());
    ASSERT_EQ(render.code, 0) << render.output;
    std::vector<fs::path> frames = framesIn(folder_ / "out");
    ASSERT_EQ(frames.size(), 8u);  // 4 moves, camera, undo, redo, colour
    EXPECT_TRUE(readBytes(frames.back()) == readBytes(folder_ / "edited.png"));
    // The undo shows: frame 5 has the pin back at its start, frame 4 has it dragged.
    EXPECT_FALSE(readBytes(frames[5]) == readBytes(frames[4]));
}

// A plan with a scalpel path, a clearance set-up and landmarks, opened and
// edited before Record (the viewer's panel records the document's state
// first): `dovetail replay` of the session, from the plan file, ends on the
// live plan (every saved field) and its frame. The path's edit moves the
// blade (frames), the lists are in the saved plan, and the events after
// Record name a pair added before it.
TEST_F(Replay, ASessionRecordedAfterAPlanWasOpenedAndEditedReplaysFromItsOwnState) {
    nlohmann::json planJson = nlohmann::json::parse(kScene);
    planJson["scalpel_paths"] = nlohmann::json::parse(R"([{"mesh": "pin", "entry": [8, 8, 20], "target": [8, 8, -4],
        "depth": 6, "margin": 2, "volume": "gel", "threshold": 0.5, "profile_samples": 8}])");
    planJson["clearances"] = nlohmann::json::parse(
        R"([{"mesh": "plate", "volume": "gel", "threshold": 0.5, "bands": {"red_below": 2, "amber_below": 5}}])");
    planJson["landmarks"] = nlohmann::json::parse(R"([{"name": "L1", "mesh": "plate", "fixed": [1, 2, 8], "moving": [1, 2, 8]},
        {"name": "L2", "mesh": "plate", "fixed": [12, 2, 8], "moving": [12, 2, 8]}])");
    const fs::path planPath = folder_ / "scenes" / "plan.json";
    writeText(planPath, planJson.dump(2));
    const fs::path sessionPath = folder_ / "sessions" / "after_plan.jsonl";
    dovetail::Document document(dovetail::loadSceneFile(planPath.string()));
    const dovetail::Scene& scene = document.scene();
    const dovetail::ObjectId pin = scene.meshes[1].id;
    // Before Record: the path turned (the pin with it), a pair removed and one added, the bands edited.
    dovetail::ScalpelPath path = scene.scalpelPaths[0];
    path.target = {14, 3, -4};
    path.depth = 9;
    document.execute(dovetail::EditScalpelPath::set(path));
    document.execute(std::make_unique<dovetail::EditLandmark>(dovetail::PlanEdit::Remove, scene.plan.landmarks[0]));
    document.execute(std::make_unique<dovetail::EditLandmark>(
        dovetail::PlanEdit::Add, dovetail::LandmarkPair{"L3", pin, {8, 8, 14}, {0, 0, 1}}));
    std::vector<dovetail::ClearanceSetup> setups = scene.clearances;
    setups[0].bands = {1.0, 3.0};
    document.execute(std::make_unique<dovetail::SetClearances>(setups));
    double now = 0.0;
    {
        dovetail::SessionRecorder recorder(document, sessionPath.string(), planPath.string(), [&now] { return now; },
                                           true);
        now = 0.25;
        document.execute(std::make_unique<dovetail::SetScalpelDepth>(pin, 14.0));
        now = 0.5;
        dovetail::LandmarkPair moved = scene.plan.landmarks.back();
        moved.fixed = {8, 7.5, 14.25};
        document.execute(std::make_unique<dovetail::EditLandmark>(dovetail::PlanEdit::Move, moved));
        now = 0.75;
        setups[0].bands.amberBelow = 4.0;
        document.execute(std::make_unique<dovetail::SetClearances>(setups));
        now = 1.0;
        document.undo();  // the bands back to 1 and 3
    }
    ASSERT_EQ(scene.plan.landmarks.size(), 2u);
    ASSERT_EQ(scene.plan.landmarks.back().name, "L3");
    const fs::path live = folder_ / "live.json", replayPlan = folder_ / "replayed.json";
    dovetail::savePlanFile(scene, live.string());
    Result replayed = runDovetail("replay " + sessionPath.string() + " -o " + (folder_ / "out").string() +
                                  " --every-event --save-plan " + replayPlan.string());
    ASSERT_EQ(replayed.code, 0) << replayed.output;
    EXPECT_EQ(readBytes(replayPlan), readBytes(live));
    Result render = runDovetail("render " + live.string() + " -o " + (folder_ / "live.png").string());
    ASSERT_EQ(render.code, 0) << render.output;
    std::vector<fs::path> frames = framesIn(folder_ / "out");
    ASSERT_FALSE(frames.empty());
    EXPECT_TRUE(readBytes(frames.back()) == readBytes(folder_ / "live.png"));
    // The file's own plan renders otherwise: the pin is elsewhere, so the frame tests the path.
    Result original = runDovetail("render " + planPath.string() + " -o " + (folder_ / "file.png").string());
    ASSERT_EQ(original.code, 0) << original.output;
    EXPECT_FALSE(readBytes(folder_ / "file.png") == readBytes(folder_ / "live.png"));
}

}  // namespace

// The viewer's Ctrl+S while recording: the plan saved over the very scene
// file the session names. The replay still starts from the scene as
// recording began (the header's copy, its mesh file found from the scene's
// folder, not the session's): the state before any event is the original
// scene's, and the end is the live document's (state and frame).
TEST_F(Replay, ASessionSurvivesThePlanSavedOverItsSceneWhileRecording) {
    // A mesh by file, named relative to the scene: the copy must resolve it as the scene did.
    writeText(folder_ / "scenes" / "tip.obj", "v 2 2 4\nv 6 2 4\nv 2 6 4\nf 1 2 3\n");
    nlohmann::json sceneJson = nlohmann::json::parse(kScene);
    sceneJson["meshes"].push_back({{"name", "tip"}, {"file", "tip.obj"}, {"color", {0.3, 0.3, 1, 0.8}}});
    const std::string scenePath = (folder_ / "scenes" / "scene.json").string();
    writeText(scenePath, sceneJson.dump(2));
    const fs::path sessionPath = folder_ / "sessions" / "saved_over.jsonl";
    dovetail::Document document(dovetail::loadSceneFile(scenePath));
    const dovetail::Scene& scene = document.scene();
    const fs::path original = folder_ / "original.json";
    dovetail::savePlanFile(scene, original.string());
    double now = 0.0;
    {
        dovetail::SessionRecorder recorder(document, sessionPath.string(), scenePath, [&now] { return now; });
        now = 0.25;
        document.execute(std::make_unique<dovetail::SetMeshPose>(
            scene.meshes[1].id, dovetail::composeTransform({5, 9, 4}, {0, 0, 30}, {1, 1, 1})));
        now = 0.5;
        document.execute(std::make_unique<dovetail::SetMeshAppearance>(
            scene.meshes[0].id, dovetail::MeshAppearance{{0.9f, 0.2f, 0.6f, 0.45f}, true}));
        dovetail::savePlanFile(scene, scenePath);  // Ctrl+S: the plan over the scene file
        now = 0.75;
        dovetail::Camera camera = scene.camera;
        camera.eye = {-20, 15, 50};
        document.execute(std::make_unique<dovetail::SetCamera>(camera));
    }
    const fs::path live = folder_ / "live.json";
    dovetail::savePlanFile(scene, live.string());
    // Meaningful only if the file on disk no longer holds the start.
    ASSERT_NE(readBytes(scenePath), readBytes(original));

    const fs::path start = folder_ / "start.json", end = folder_ / "end.json";
    Result atStart = runDovetail("replay " + sessionPath.string() + " -o " + (folder_ / "start").string() +
                                 " --until 0 --save-plan " + start.string());
    ASSERT_EQ(atStart.code, 0) << atStart.output;
    EXPECT_EQ(readBytes(start), readBytes(original));
    Result atEnd = runDovetail("replay " + sessionPath.string() + " -o " + (folder_ / "out").string() +
                               " --every-event --save-plan " + end.string());
    ASSERT_EQ(atEnd.code, 0) << atEnd.output;
    EXPECT_EQ(readBytes(end), readBytes(live));
    Result render = runDovetail("render " + live.string() + " -o " + (folder_ / "live.png").string());
    ASSERT_EQ(render.code, 0) << render.output;
    std::vector<fs::path> frames = framesIn(folder_ / "out");
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_TRUE(readBytes(frames.back()) == readBytes(folder_ / "live.png"));
    // The first frame is the original scene with the first event only: the
    // pin moved, the plate still green (the saved file has it pink).
    EXPECT_FALSE(readBytes(frames[0]) == readBytes(frames[1]));
}

// A header whose embedded scene is broken: exit 2 naming the session file,
// the header line and the field, and nothing written.
TEST_F(Replay, ABrokenEmbeddedSceneExitsTwoNamingTheSessionAndTheField) {
    const std::string hash = dovetail::fileSha256((folder_ / "scenes" / "scene.json").string());
    const fs::path s = folder_ / "sessions" / "s.jsonl";
    struct Case {
        std::string sceneJson, expected;
    };
    for (const Case& c : {Case{"[1, 2]", ": line 1: scene_json: expected an object"},
                          Case{R"({"meshes": [{"name": "m", "file": "missing.obj"}]})", ": line 1: scene_json: meshes[0]"}}) {
        writeText(s, R"({"dovetail_session": 2, "scene": "../scenes/scene.json", "scene_sha256": ")" + hash +
                         R"(", "scene_json": )" + c.sceneJson + "}\n" + kEvents[0] + "\n");
        Result r = runDovetail("replay " + s.string() + " -o " + (folder_ / "out").string());
        EXPECT_EQ(r.code, 2) << r.output;
        EXPECT_NE(r.output.find(s.string() + c.expected), std::string::npos) << r.output;
        expectNothingWritten();
    }
}
