// The viewer's replay timeline without a window: its state at any time (played,
// stepped, sought back and forth) is the state `dovetail replay` reaches
// (SessionPlayer on a fresh document), a user's edit takes over, and a
// recording started after a takeover replays to the document's state.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "edit/scene_commands.h"
#include "edit/session_player.h"
#include "io/scene_file.h"
#include "io/session_file.h"
#include "io/session_scene.h"
#include "ui/replay_timeline.h"
#include "ui/session_recording.h"

namespace dovetail {
namespace {

namespace fs = std::filesystem;

const char* const kScene = R"({
  "volumes": [{"name": "gel", "procedural": {"kind": "box", "dims": [4, 4, 4], "spacing": [2, 2, 2], "value": 1},
               "transfer_function": {"points": [[0, 0.2, 0.5, 1.0, 0.01], [1, 0.2, 0.5, 1.0, 0.01]]}}],
  "meshes": [{"name": "plate", "procedural": {"kind": "box", "size": [4, 3, 1]}, "color": [1, 0.5, 0.2, 0.6]}],
  "camera": {"eye": [0, 0, 50], "center": [0, 0, 0]}})";

// Six events over 2.5 s, two sharing t = 1; the camera, a pose, an opacity
// scale, a colour, render settings.
const char* const kEvents =
    R"({"t": 0.0, "camera": {"eye": [0, 10, 50], "center": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 30}}
{"t": 0.5, "mesh": "plate", "transform": [1, 0, 0, 2.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}
{"t": 1.0, "mesh": "plate", "transform": [1, 0, 0, 5, 0, 1, 0, 1, 0, 0, 1, 0, 0, 0, 0, 1]}
{"t": 1.0, "volume": "gel", "opacity_scale": 0.25}
{"t": 2.0, "mesh": "plate", "color": [0, 1, 0, 0.5]}
{"t": 2.5, "render": {"slices": 17}}
)";

class ReplayTimelineTest : public ::testing::Test {
protected:
    void SetUp() override {
        folder = fs::temp_directory_path() / ("dovetail-replay-timeline-" + std::to_string(::getpid()));
        fs::create_directories(folder);
        scenePath = (folder / "scene.json").string();
        std::ofstream(scenePath) << kScene;
        sessionPath = (folder / "session.jsonl").string();
        std::ofstream(sessionPath) << R"({"dovetail_session": 1, "scene": "scene.json", "scene_sha256": ")"
                                   << fileSha256(scenePath) << "\"}\n"
                                   << kEvents;
    }
    void TearDown() override { fs::remove_all(folder); }

    // The state `dovetail replay` shows at `time`: a fresh document, the player.
    Scene replayed(const std::string& session, double time) const {
        Document document(loadSceneFile(scenePath));
        SessionPlayer player(document, readSessionFile(session));
        player.advanceTo(time);
        return document.scene();
    }

    fs::path folder;
    std::string scenePath, sessionPath;
};

TEST_F(ReplayTimelineTest, SoughtForwardAndBackTheStateIsReplays) {
    Document document(loadSceneFile(scenePath));
    ReplayTimeline timeline(document, readSessionFile(sessionPath), scenePath);
    EXPECT_EQ(timeline.duration(), 2.5);
    EXPECT_EQ(timeline.applied(), 1u) << "opened at time 0, with the event of t = 0";
    EXPECT_TRUE(document.scene() == replayed(sessionPath, 0.0));
    // Backward seeks included: each must undo what the later events did.
    for (double t : {1.0, 2.5, 0.5, 0.0, 2.0, 0.99, 1.0, 0.25}) {
        timeline.seek(t);
        EXPECT_EQ(timeline.time(), t);
        EXPECT_TRUE(document.scene() == replayed(sessionPath, t)) << "at t = " << t;
    }
    // Before the first event's time nothing is applied but the scene itself.
    timeline.seek(-1.0);
    EXPECT_EQ(timeline.applied(), 1u) << "the t = 0 event counts at time 0";
    EXPECT_TRUE(document.scene() == replayed(sessionPath, 0.0));
}

TEST_F(ReplayTimelineTest, PlayingFollowsTheSessionsTimesAtTheSpeedChosen) {
    Document document(loadSceneFile(scenePath));
    ReplayTimeline timeline(document, readSessionFile(sessionPath), scenePath);
    timeline.setSpeed(2.0);
    timeline.play();
    // 0.25 s of wall clock at 2x is 0.5 s of the session: the pose event of t = 0.5 is due.
    EXPECT_TRUE(timeline.advance(0.25));
    EXPECT_EQ(timeline.time(), 0.5);
    EXPECT_EQ(timeline.applied(), 2u);
    EXPECT_TRUE(document.scene() == replayed(sessionPath, 0.5));
    // A slow frame (3 s of wall clock) skips frames, not events: every event to the end, then a pause.
    timeline.advance(3.0);
    EXPECT_EQ(timeline.time(), 2.5);
    EXPECT_EQ(timeline.applied(), 6u);
    EXPECT_FALSE(timeline.playing());
    EXPECT_TRUE(document.scene() == replayed(sessionPath, 2.5));
    // Speeds are held to the panel's range.
    timeline.setSpeed(100.0);
    EXPECT_EQ(timeline.speed(), ReplayTimeline::kFastest);
    timeline.setSpeed(0.0);
    EXPECT_EQ(timeline.speed(), ReplayTimeline::kSlowest);
    // Play at the end starts again from the beginning.
    timeline.play();
    EXPECT_EQ(timeline.time(), 0.0);
    EXPECT_TRUE(document.scene() == replayed(sessionPath, 0.0));
}

TEST_F(ReplayTimelineTest, StepsGoOneEventAtATime) {
    Document document(loadSceneFile(scenePath));
    ReplayTimeline timeline(document, readSessionFile(sessionPath), scenePath);
    const SessionFile session = readSessionFile(sessionPath);
    for (size_t k = 2; k <= 6; ++k) {
        timeline.stepForward();
        EXPECT_EQ(timeline.applied(), k);
        EXPECT_EQ(timeline.time(), session.events[k - 1].t);
    }
    timeline.stepForward();  // none left
    EXPECT_EQ(timeline.applied(), 6u);
    timeline.stepBack();
    timeline.stepBack();
    // After 4 events: the pose of t = 1 and the opacity scale, not the colour.
    EXPECT_EQ(timeline.applied(), 4u);
    EXPECT_EQ(timeline.time(), 1.0);
    EXPECT_EQ(document.scene().meshes[0].transform[3].x, 5.0);
    EXPECT_EQ(document.scene().volumes[0].opacityScale, 0.25);
    EXPECT_EQ(document.scene().meshes[0].color, loadSceneFile(scenePath).meshes[0].color);
    EXPECT_EQ(document.scene().render.slices, loadSceneFile(scenePath).render.slices);
}

TEST_F(ReplayTimelineTest, AUserEditTakesOverAndPlayGoesBackToTheSession) {
    Document document(loadSceneFile(scenePath));
    ReplayTimeline timeline(document, readSessionFile(sessionPath), scenePath);
    timeline.play();
    timeline.advance(0.75);
    EXPECT_FALSE(timeline.takenOver());
    glm::dmat4 dragged(1.0);
    dragged[3] = glm::dvec4(-7.0, 3.0, 1.0, 1.0);
    document.execute(std::make_unique<SetMeshPose>(document.scene().meshes[0].id, dragged));
    EXPECT_TRUE(timeline.takenOver());
    EXPECT_FALSE(timeline.playing()) << "an edit pauses playback";
    EXPECT_FALSE(timeline.advance(1.0)) << "paused: the session does not overwrite the user's edit";
    EXPECT_EQ(document.scene().meshes[0].transform, dragged);
    EXPECT_TRUE(document.canUndo()) << "the user's edit is an ordinary undo step";
    timeline.play();
    EXPECT_FALSE(timeline.takenOver());
    EXPECT_TRUE(document.scene() == replayed(sessionPath, 0.75));
}

// docs/session-format.md, "Recording from a replay".
TEST_F(ReplayTimelineTest, ARecordingAfterATakeoverReplaysToTheSameState) {
    Document document(loadSceneFile(scenePath));
    ReplayTimeline timeline(document, readSessionFile(sessionPath), scenePath);
    timeline.seek(1.0);
    glm::dmat4 dragged(1.0);
    dragged[3] = glm::dvec4(-7.0, 3.0, 1.0, 1.0);
    document.execute(std::make_unique<SetMeshPose>(document.scene().meshes[0].id, dragged));  // before Record
    const std::string continued = (folder / "continued.jsonl").string();
    double seconds = 0.0;
    {
        auto recorder = startSessionRecording(document, continued, scenePath, &timeline, [&seconds] { return seconds; });
        seconds = 0.5;
        document.execute(std::make_unique<SetVolumeOpacityScale>(document.scene().volumes[0].id, 0.75));
        seconds = 1.25;
        Camera camera = document.scene().camera;
        camera.eye = glm::dvec3(30, 0, 40);
        document.execute(std::make_unique<SetCamera>(camera));
    }  // Stop
    SessionFile session = readSessionFile(continued);
    EXPECT_EQ(session.header.scene, "scene.json");
    EXPECT_EQ(session.header.sceneSha256, fileSha256(scenePath));
    // The replayed events up to the takeover come first, as in their file.
    const SessionFile original = readSessionFile(sessionPath);
    ASSERT_GT(session.events.size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(session.events[i].t, original.events[i].t);
        EXPECT_EQ(session.events[i].change, original.events[i].change);
    }
    // Then the state at t = 1 (the drag among it), then the edits at 1 + their seconds.
    EXPECT_EQ(session.events[4].t, 1.0);
    EXPECT_EQ(session.events.back().t, 2.25);
    EXPECT_TRUE(replayed(continued, std::numeric_limits<double>::infinity()) == document.scene());
    // Not merely the original session's end state.
    EXPECT_FALSE(replayed(sessionPath, 2.5) == document.scene());
}

// A session carrying its scene (format 2) whose file was saved over since:
// Record after a replay continues from the session's copy, not the file, so
// the continued session replays (from its own copy) to the window's state.
TEST_F(ReplayTimelineTest, AContinuedSessionKeepsTheScenesCopyOfTheSessionItContinues) {
    const nlohmann::json copy = nlohmann::json::parse(kScene);
    const std::string copyHash = fileSha256(scenePath);
    std::ofstream(sessionPath) << sessionHeaderLine({"scene.json", copyHash, "", copy}) << kEvents;
    nlohmann::json savedOver = copy;
    savedOver["meshes"][0]["color"] = {0.1, 0.2, 0.9, 0.3};
    std::ofstream(scenePath) << savedOver.dump(2);
    std::vector<std::string> warnings;
    Document document(sessionStartScene(readSessionFile(sessionPath), false, warnings));
    ReplayTimeline timeline(document, readSessionFile(sessionPath), scenePath);
    timeline.seek(1.0);
    const std::string continued = (folder / "continued.jsonl").string();
    double seconds = 0.0;
    {
        auto recorder = startSessionRecording(document, continued, scenePath, &timeline, [&seconds] { return seconds; });
        seconds = 0.5;
        document.execute(std::make_unique<SetVolumeOpacityScale>(document.scene().volumes[0].id, 0.75));
    }
    SessionFile session = readSessionFile(continued);
    EXPECT_EQ(session.header.sceneJson, copy);
    EXPECT_EQ(session.header.sceneSha256, copyHash);
    Document again(sessionStartScene(session, false, warnings));
    SessionPlayer player(again, session);
    player.advanceTo(std::numeric_limits<double>::infinity());
    EXPECT_TRUE(again.scene() == document.scene());
}

}  // namespace
}  // namespace dovetail
