// Adding, changing and removing a scalpel path: one undoable edit each, the
// blade placed on the path, the JSON form (a session event) read back to the
// same edit, and bad paths refused naming what is wrong.
#include <gtest/gtest.h>

#include "edit/command_registry.h"
#include "edit/document.h"
#include "edit/scalpel_depth_command.h"
#include "edit/scalpel_path_command.h"
#include "edit/session_player.h"
#include "edit/session_recorder.h"
#include "io/input_error.h"
#include "io/scene_file.h"
#include "io/session_file.h"
#include "planning/scalpel_path.h"
#include "tests/edit/session_test_files.h"

using namespace dovetail;

namespace {

Scene bladeScene() {
    return parseSceneText(R"({
      "volumes": [{"name": "vessels", "procedural": {"kind": "sphere", "dims": [8, 8, 8]},
                   "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]]}}],
      "meshes": [{"name": "scalpel", "procedural": {"kind": "box", "size": [10, 1, 1]},
                  "transform": {"translate": [3, 4, 5]}},
                 {"name": "plate", "procedural": {"kind": "box", "size": [4, 3, 1]}}],
      "camera": {"eye": [0, 0, 50], "center": [0, 0, 0]}
    })", "blade.json", ".");
}

ScalpelPath straightDown(ObjectId mesh) {
    ScalpelPath path;
    path.mesh = mesh;
    path.entry = {0, 0, 30};
    path.target = {0, 0, -10};
    path.depth = 5.0;
    return path;
}

ScalpelPath withDepth(ScalpelPath path, double depth) {
    path.depth = depth;
    return path;
}

glm::dvec3 tipOf(const Scene& scene) { return glm::dvec3(scene.meshes[0].transform[3]); }

// Applies `command`'s event as a session player would: read back by the registry.
void replay(const Command& command, const Scene& before, Scene& scene) {
    std::unique_ptr<Command> read =
        CommandRegistry::standard().fromJson(command.toJson(before), scene, "s.jsonl: line 2");
    read->check(scene);
    read->apply(scene);
}

}  // namespace

TEST(ScalpelPathEdit, AddingPlacesTheBladeAndUndoTakesBoth) {
    Document document(bladeScene());
    const ObjectId scalpel = document.scene().meshes[0].id;
    const glm::dmat4 before = document.scene().meshes[0].transform;
    ASSERT_TRUE(document.execute(EditScalpelPath::set(straightDown(scalpel))));
    ASSERT_EQ(document.scene().scalpelPaths.size(), 1u);
    EXPECT_EQ(document.scene().scalpelPaths[0], straightDown(scalpel));
    // The tip 5 mm down from the entry, the pose the path's.
    EXPECT_NEAR(glm::length(tipOf(document.scene()) - glm::dvec3(0, 0, 25)), 0.0, 1e-12);
    EXPECT_EQ(document.scene().meshes[0].transform, scalpelPose(straightDown(scalpel)));
    EXPECT_EQ(document.undoName(), "Add a path for 'scalpel'");
    ASSERT_TRUE(document.undo());
    EXPECT_TRUE(document.scene().scalpelPaths.empty());
    EXPECT_EQ(document.scene().meshes[0].transform, before);
    EXPECT_FALSE(document.isModified());
    ASSERT_TRUE(document.redo());
    EXPECT_EQ(document.scene().scalpelPaths[0], straightDown(scalpel));
}

TEST(ScalpelPathEdit, ChangingTheEntryMovesTheBladeOntoTheNewLine) {
    Document document(bladeScene());
    const ObjectId scalpel = document.scene().meshes[0].id;
    document.execute(EditScalpelPath::set(straightDown(scalpel)));
    ScalpelPath moved = straightDown(scalpel);
    moved.entry = {30, 0, -10};  // now along -x to the target, 40 mm
    ASSERT_TRUE(document.execute(EditScalpelPath::set(moved)));
    EXPECT_EQ(document.undoName(), "Edit the path of 'scalpel'");
    EXPECT_NEAR(glm::length(tipOf(document.scene()) - glm::dvec3(25, 0, -10)), 0.0, 1e-12);
    // The blade's handle (+x) behind the tip: toward the entry.
    EXPECT_NEAR(glm::length(glm::dvec3(document.scene().meshes[0].transform[0]) - glm::dvec3(1, 0, 0)), 0.0, 1e-12);
    ASSERT_TRUE(document.undo());
    EXPECT_EQ(document.scene().scalpelPaths[0], straightDown(scalpel));
    EXPECT_NEAR(glm::length(tipOf(document.scene()) - glm::dvec3(0, 0, 25)), 0.0, 1e-12);
    // The depth edit still works on the path, and the margin and structure are kept by a set.
    ScalpelPath measured = straightDown(scalpel);
    measured.margin = 3.5;
    measured.structure = {document.scene().volumes[0].id, 0.5};
    ASSERT_TRUE(document.execute(EditScalpelPath::set(measured)));
    ASSERT_TRUE(document.execute(std::make_unique<SetScalpelDepth>(scalpel, 12.0)));
    EXPECT_EQ(document.scene().scalpelPaths[0].margin, 3.5);
    EXPECT_EQ(document.scene().scalpelPaths[0].structure, measured.structure);
    EXPECT_NEAR(glm::length(tipOf(document.scene()) - glm::dvec3(0, 0, 18)), 0.0, 1e-12);
}

TEST(ScalpelPathEdit, RemovingLeavesTheBladeAndUndoPutsThePathBackInPlace) {
    Document document(bladeScene());
    const ObjectId scalpel = document.scene().meshes[0].id, plate = document.scene().meshes[1].id;
    ScalpelPath platePath = straightDown(plate);
    platePath.entry = {5, 5, 5};
    document.execute(EditScalpelPath::set(straightDown(scalpel)));
    document.execute(EditScalpelPath::set(platePath));
    const Scene before = document.scene();
    ASSERT_TRUE(document.execute(EditScalpelPath::remove(scalpel)));
    ASSERT_EQ(document.scene().scalpelPaths.size(), 1u);
    EXPECT_EQ(document.scene().scalpelPaths[0].mesh, plate);
    EXPECT_EQ(document.scene().meshes[0].transform, before.meshes[0].transform);
    ASSERT_TRUE(document.undo());
    EXPECT_EQ(document.scene(), before);  // the scalpel's path first again
    ASSERT_TRUE(document.execute(EditScalpelPath::remove(scalpel)));
    EXPECT_THROW(document.execute(EditScalpelPath::remove(scalpel)), std::invalid_argument)
        << "a removed path removed again";
}

TEST(ScalpelPathEdit, SessionEventsReadBackAndReplayToTheSameScene) {
    const Scene start = bladeScene();
    const ObjectId scalpel = start.meshes[0].id;
    ScalpelPath path = straightDown(scalpel);
    path.structure = {start.volumes[0].id, 0.5};
    path.margin = 1.25;
    Document document(start);
    Scene replayed = start;
    // Each edit and each undo as the recorder hears it, replayed from JSON.
    document.addListener([&](const Command& command, CommandOrigin) {
        replay(command, document.scene(), replayed);
        EXPECT_EQ(replayed, document.scene()) << command.toJson(document.scene()).dump();
    });
    document.execute(EditScalpelPath::set(path));
    ScalpelPath moved = path;
    moved.target = {10, 0, -10};
    document.execute(EditScalpelPath::set(moved));
    document.undo();
    document.execute(EditScalpelPath::remove(scalpel));
    document.undo();
    EXPECT_EQ(replayed, document.scene());

    const nlohmann::json event = EditScalpelPath::set(path)->toJson(start);
    EXPECT_EQ(event.at("scalpel_path"), "scalpel");
    EXPECT_EQ(event.at("set").at("volume"), "vessels");
    EXPECT_EQ(event.at("set").at("margin"), 1.25);
    EXPECT_EQ(EditScalpelPath::remove(scalpel)->toJson(start),
              nlohmann::json::parse(R"({"scalpel_path": "scalpel", "remove": true})"));
}

TEST(ScalpelPathEdit, BadPathsAreRefusedNamingTheProblem) {
    const Scene scene = bladeScene();
    const ObjectId scalpel = scene.meshes[0].id;
    Document document(scene);
    ScalpelPath same = straightDown(scalpel);
    same.target = same.entry;
    try {
        document.execute(EditScalpelPath::set(same));
        FAIL() << "a path with its target on its entry was taken";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("target: equals the entry"), std::string::npos) << error.what();
    }
    ScalpelPath deep = straightDown(scalpel);
    deep.depth = 41.0;  // past the target, 40 mm away
    EXPECT_THROW(document.execute(EditScalpelPath::set(deep)), std::invalid_argument);
    ScalpelPath negative = straightDown(scalpel);
    negative.margin = -1.0;
    EXPECT_THROW(document.execute(EditScalpelPath::set(negative)), std::invalid_argument);
    ScalpelPath ownStructure = straightDown(scalpel);
    ownStructure.structure = {scalpel, std::nullopt};
    EXPECT_THROW(document.execute(EditScalpelPath::set(ownStructure)), std::invalid_argument);
    EXPECT_TRUE(document.scene().scalpelPaths.empty());
    EXPECT_EQ(document.undoCount(), 0u);

    auto readError = [&](const char* text) {
        try {
            CommandRegistry::standard().fromJson(nlohmann::json::parse(text), scene, "s.jsonl: line 7");
        } catch (const InputError& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(readError(R"({"scalpel_path": "knife", "remove": true})")
                  .find("s.jsonl: line 7: scalpel_path: no mesh named 'knife'"),
              std::string::npos);
    EXPECT_NE(readError(R"({"scalpel_path": "scalpel", "remove": true})").find("has no scalpel path"),
              std::string::npos);
    EXPECT_NE(readError(R"({"scalpel_path": "scalpel", "set": {"entry": [0, 0, 0]}})").find("set: expected 'target'"),
              std::string::npos);
    EXPECT_NE(readError(R"({"scalpel_path": "scalpel", "set": {"entry": [0, 0, 0], "target": [1, 0, 0],
                           "volume": "vessels"}})").find("expected 'threshold' with 'volume'"),
              std::string::npos);
}

// Recorded to a session file and played back on the scene file, as
// `dovetail view --record` and `dovetail replay` do: a path added, changed,
// the blade advanced by a drag, an undo, the path removed and put back.
TEST(ScalpelPathEdit, ARecordedSessionReplaysThePathEdits) {
    namespace fs = std::filesystem;
    const fs::path folder = dovetail::testing::sessionScratch("scalpel_path");
    const std::string scenePath = dovetail::testing::writeText(folder / "scenes" / "scene.json",
                                                            dovetail::testing::kSessionSceneText);
    const std::string sessionPath = (folder / "s.jsonl").string();
    Document document(loadSceneFile(scenePath));
    const ObjectId plate = document.scene().meshes[0].id;
    double now = 0.0;
    {
        SessionRecorder recorder(document, sessionPath, scenePath, [&] { return now; });
        ScalpelPath path = straightDown(plate);
        path.structure = {document.scene().volumes[0].id, 0.5};
        document.execute(EditScalpelPath::set(path));
        now = 0.5;
        path.target = {5, 0, -10};
        document.execute(EditScalpelPath::set(withDepth(path, 7.0)));
        document.beginGesture();
        for (double depth : {8.0, 9.5, 11.0}) {
            now += 0.125;
            document.execute(std::make_unique<SetScalpelDepth>(plate, depth));
        }
        document.endGesture();
        now = 1.5;
        document.undo();
        document.execute(EditScalpelPath::remove(plate));
        now = 2.0;
        document.undo();
        EXPECT_EQ(recorder.eventsWritten(), 8u);
    }
    SessionFile session = readSessionFile(sessionPath);
    Document replayed(loadSceneFile((fs::path(session.directory) / session.header.scene).string()));
    SessionPlayer player(replayed, session);
    player.advanceTo(player.duration());
    EXPECT_EQ(player.applied(), 8u);
    EXPECT_TRUE(replayed.scene() == document.scene());
    ASSERT_EQ(replayed.scene().scalpelPaths.size(), 1u);
    EXPECT_EQ(replayed.scene().scalpelPaths[0].depth, 7.0);
}
