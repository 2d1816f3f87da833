// Recording a Document's edits and playing them back: the recorder's lines,
// the player's timeline, and a scripted interaction round-tripped to an
// equal scene.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "edit/document.h"
#include "edit/scene_commands.h"
#include "edit/session_player.h"
#include "edit/session_recorder.h"
#include "io/input_error.h"
#include "io/scene_file.h"
#include "io/session_file.h"
#include "scene/transform.h"
#include "tests/edit/edit_test_scene.h"
#include "tests/edit/session_test_files.h"
#include "tests/io/scene_difference.h"

using namespace dovetail;
using namespace dovetail::testing;
namespace fs = std::filesystem;

namespace {

glm::dmat4 placed(double x, double angle) { return composeTransform({x, 0.5, -x}, {0, angle, 0}, {1, 1, 1}); }

// A clock a test moves by hand.
struct ManualClock {
    double now = 0.0;
    SessionRecorder::Clock clock() {
        return [this] { return now; };
    }
};

// A scripted interaction: a drag, an undo and redo, colours, a transfer
// function, a hidden volume, the camera and the render settings.
void interact(Document& document, ManualClock& time) {
    const Scene& scene = document.scene();
    document.beginGesture();
    for (int step = 1; step <= 3; ++step) {
        time.now = 0.25 + 0.125 * step;  // exact in binary: 0.375, 0.5, 0.625
        document.execute(std::make_unique<SetMeshPose>(kPlate, placed(step / 3.0, 10.0 * step)));
    }
    document.endGesture();
    time.now = 1.0;
    document.execute(std::make_unique<SetMeshAppearance>(kScrew, MeshAppearance{{0.2f, 0.9f, 0.4f, 0.35f}, true}));
    time.now = 1.5;
    document.undo();  // recorded as the inverse: the screw's colour back
    time.now = 1.75;
    document.redo();
    TransferFunction bone = scene.volumes[0].transfer;
    bone.points.insert(bone.points.begin() + 1, {1.0 / 3, {0.9, 0.85, 0.7, 0.05}});
    time.now = 2.0;
    document.execute(std::make_unique<SetVolumeTransferFunction>(kCt, bone));
    document.execute(std::make_unique<SetVolumeVisibility>(kMr, false));
    document.execute(std::make_unique<SetVolumeOpacityScale>(kCt, 0.375));
    Camera camera = scene.camera;
    camera.eye = {-25.0 / 3, 31.0 / 7, 44.0 / 3};
    time.now = 2.5;
    document.execute(std::make_unique<SetCamera>(camera));
    RenderSettings settings = scene.render;
    settings.slices = 37;
    time.now = 3.0;
    document.execute(std::make_unique<SetRenderSettings>(settings));
}

TEST(SessionRecording, AScriptedInteractionReplaysToAnEqualScene) {
    fs::path folder = sessionScratch("round_trip");
    std::string scenePath = writeText(folder / "scenes" / "scene.json", kSessionSceneText);
    std::string sessionPath = (folder / "sessions" / "s.jsonl").string();
    fs::create_directories(folder / "sessions");
    Document document(loadSceneFile(scenePath));
    ManualClock time;
    size_t written = 0;
    {
        SessionRecorder recorder(document, sessionPath, scenePath, time.clock());
        interact(document, time);
        written = recorder.eventsWritten();
    }
    // 3 moves, colour, its undo and redo, transfer function, visibility, opacity, camera, render.
    EXPECT_EQ(written, 11u);

    SessionFile session = readSessionFile(sessionPath);
    EXPECT_EQ(session.header.scene, "../scenes/scene.json");
    EXPECT_EQ(session.header.sceneSha256, fileSha256(scenePath));
    ASSERT_EQ(session.events.size(), written);
    EXPECT_EQ(session.events[0].t, 0.375);
    EXPECT_EQ(session.events[4].t, 1.5);
    EXPECT_EQ(session.events[4].change["mesh"], "screw");
    EXPECT_TRUE(session.warnings.empty());

    Document replayed(loadSceneFile((fs::path(session.directory) / session.header.scene).string()));
    SessionPlayer player(replayed, session);
    player.advanceTo(player.duration());
    EXPECT_EQ(player.applied(), written);
    EXPECT_EQ(sceneDifference(replayed.scene(), document.scene()), "");
    EXPECT_TRUE(replayed.scene() == document.scene());
}

TEST(SessionRecording, TheStateAtATimeHasEveryEventUpToIt) {
    fs::path folder = sessionScratch("timeline");
    std::string scenePath = writeText(folder / "scene.json", kSessionSceneText);
    std::string sessionPath = (folder / "s.jsonl").string();
    Document document(loadSceneFile(scenePath));
    ManualClock time;
    {
        SessionRecorder recorder(document, sessionPath, scenePath, time.clock());
        interact(document, time);
    }
    Document replayed(loadSceneFile(scenePath));
    SessionPlayer player(replayed, readSessionFile(sessionPath));
    EXPECT_EQ(player.advanceTo(0.3), 0u);
    EXPECT_EQ(player.advanceTo(0.375), 1u);  // an event at exactly T is part of the state at T
    EXPECT_EQ(player.advanceTo(0.499), 0u);
    EXPECT_EQ(replayed.scene().meshes[0].transform, placed(1.0 / 3.0, 10.0));
    player.advanceTo(1.5);  // moves, colour and its undo
    EXPECT_EQ(player.applied(), 5u);
    EXPECT_EQ(replayed.scene().meshes[1].color, loadSceneFile(scenePath).meshes[1].color);
    EXPECT_TRUE(player.step());
    EXPECT_EQ(replayed.scene().meshes[1].color, glm::vec4(0.2f, 0.9f, 0.4f, 0.35f));
    player.advanceTo(100.0);
    EXPECT_FALSE(player.step());
    EXPECT_EQ(replayed.scene().render.slices, 37);
}

TEST(SessionRecording, TheCurrentStateCanOpenTheSession) {
    fs::path folder = sessionScratch("current_state");
    std::string scenePath = writeText(folder / "scene.json", kSessionSceneText);
    std::string sessionPath = (folder / "s.jsonl").string();
    Document document(loadSceneFile(scenePath));
    ManualClock time;
    interact(document, time);  // edited before recording starts
    { SessionRecorder recorder(document, sessionPath, scenePath, time.clock(), true); }
    Document replayed(loadSceneFile(scenePath));
    SessionPlayer player(replayed, readSessionFile(sessionPath));
    player.advanceTo(0.0);
    EXPECT_EQ(sceneDifference(replayed.scene(), document.scene()), "");
}

TEST(SessionRecording, RefusesASceneWhoseNamesClash) {
    fs::path folder = sessionScratch("clash");
    std::string text = kSessionSceneText;
    text.replace(text.find("\"screw\""), 7, "\"plate\"");
    std::string scenePath = writeText(folder / "scene.json", text);
    Document document(loadSceneFile(scenePath));
    try {
        SessionRecorder recorder(document, (folder / "s.jsonl").string(), scenePath);
        FAIL() << "recorded a scene with two meshes named 'plate'";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("'plate'"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("scene.json"), std::string::npos) << error.what();
    }
    EXPECT_FALSE(fs::exists(folder / "s.jsonl"));
}

TEST(SessionPlayer, AnUnknownObjectIsAnErrorNamingItsLineBeforeAnythingIsApplied) {
    std::string header = R"({"dovetail_session": 1, "scene": "scene.json", "scene_sha256": "00"})" "\n";
    SessionFile session = parseSessionText(header + R"({"t": 0, "mesh": "plate", "visible": false})" "\n"
                                                    R"({"t": 1, "mesh": "scalpel", "visible": false})" "\n",
                                           "s.jsonl", ".");
    Document document(editTestScene());
    const Scene before = document.scene();
    try {
        SessionPlayer player(document, session);
        FAIL() << "accepted a session naming an object the scene lacks";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("s.jsonl: line 3"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("no mesh named 'scalpel'"), std::string::npos) << error.what();
    }
    EXPECT_TRUE(document.scene() == before);
}

TEST(SessionPlayer, PinnedRenderKeysKeepTheirValues) {
    std::string header = R"({"dovetail_session": 1, "scene": "scene.json", "scene_sha256": "00"})" "\n";
    SessionFile session = parseSessionText(header + R"({"t": 0, "render": {"slices": 8, "width": 640}})" "\n"
                                                    R"({"t": 1, "render": {"width": 320}})" "\n",
                                           "s.jsonl", ".");
    Document document(editTestScene());
    int width = document.scene().render.width;
    SessionPlayer player(document, session, {"width"});
    player.advanceTo(5);
    EXPECT_EQ(player.applied(), 2u);
    EXPECT_EQ(document.scene().render.slices, 8);
    EXPECT_EQ(document.scene().render.width, width);
}

}  // namespace
