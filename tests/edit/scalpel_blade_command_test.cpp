// Changing the blade of a scalpel path: the path handed to another mesh in
// one undo step (its place in the list and its values kept, the new blade on
// it at its depth, the old one left where it is), its session event read back
// to the same edit, a recorded session replayed, the plan's round trip, and
// the refusals naming what is wrong.
#include <gtest/gtest.h>

#include "edit/command_registry.h"
#include "edit/document.h"
#include "edit/scalpel_blade_command.h"
#include "edit/scalpel_depth_command.h"
#include "edit/scalpel_path_command.h"
#include "edit/session_player.h"
#include "edit/session_recorder.h"
#include "io/input_error.h"
#include "io/plan_file.h"
#include "io/scene_file.h"
#include "io/session_file.h"
#include "planning/scalpel_path.h"
#include "tests/edit/session_test_files.h"

using namespace dovetail;

namespace {

// Three meshes and a volume; "scalpel" has a path measured to the volume.
Scene bladeScene() {
    return parseSceneText(R"({
      "volumes": [{"name": "vessels", "procedural": {"kind": "sphere", "dims": [8, 8, 8]},
                   "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]]}}],
      "meshes": [{"name": "scalpel", "procedural": {"kind": "box", "size": [10, 1, 1]}},
                 {"name": "knife", "procedural": {"kind": "box", "size": [12, 2, 1]},
                  "transform": {"translate": [40, -3, 7], "rotate_deg": [0, 30, 0]}},
                 {"name": "plate", "procedural": {"kind": "box", "size": [4, 3, 1]},
                  "transform": {"translate": [-20, 0, 0]}}],
      "scalpel_paths": [{"mesh": "plate", "entry": [-20, 0, 10], "target": [-20, 0, 0], "depth": 2},
                        {"mesh": "scalpel", "entry": [0, 0, 30], "target": [0, 0, -10], "depth": 5, "margin": 3,
                         "volume": "vessels", "threshold": 0.5, "profile_samples": 32}],
      "camera": {"eye": [0, 0, 50], "center": [0, 0, 0]}
    })", "blade.json", ".");
}

ObjectId meshId(const Scene& scene, size_t index) { return scene.meshes.at(index).id; }

}  // namespace

TEST(ScalpelBladeEdit, ThePathGoesToTheNewBladeWhichGoesOntoItOneUndoStep) {
    Document document(bladeScene());
    const Scene before = document.scene();
    const ObjectId scalpel = meshId(before, 0), knife = meshId(before, 1);
    // The scalpel sits where its file put it, not on its path: the change must leave it there.
    ASSERT_NE(before.meshes[0].transform, scalpelPose(before.scalpelPaths[1]));
    ASSERT_TRUE(document.execute(std::make_unique<ChangeScalpelBlade>(scalpel, knife)));
    const Scene& after = document.scene();
    ASSERT_EQ(after.scalpelPaths.size(), 2u);
    ScalpelPath expected = before.scalpelPaths[1];
    expected.mesh = knife;
    EXPECT_EQ(after.scalpelPaths[1], expected) << "same place in the list, every value kept";
    EXPECT_EQ(after.scalpelPaths[0], before.scalpelPaths[0]);
    EXPECT_EQ(after.meshes[1].transform, scalpelPose(expected)) << "the knife on the path at its depth";
    // Its tip 5 mm down from the entry (the blade's tip is its origin, docs/scene-format.md).
    EXPECT_NEAR(glm::length(glm::dvec3(after.meshes[1].transform[3]) - glm::dvec3(0, 0, 25)), 0.0, 1e-12);
    EXPECT_EQ(after.meshes[0].transform, before.meshes[0].transform) << "the old blade stays where it is";
    EXPECT_EQ(document.undoCount(), 1u);
    EXPECT_EQ(document.undoName(), "Blade of the path: 'knife' for 'scalpel'");
    // The depth slider now drives the knife.
    ASSERT_TRUE(document.execute(std::make_unique<SetScalpelDepth>(knife, 12.0)));
    EXPECT_NEAR(glm::length(glm::dvec3(document.scene().meshes[1].transform[3]) - glm::dvec3(0, 0, 18)), 0.0, 1e-12);
    document.undo();
    ASSERT_TRUE(document.undo());
    EXPECT_TRUE(document.scene() == before);
    EXPECT_FALSE(document.isModified());
    ASSERT_TRUE(document.redo());
    EXPECT_EQ(document.scene().scalpelPaths[1], expected);
    EXPECT_EQ(document.scene().meshes[1].transform, scalpelPose(expected));
}

// What a listener hears (an undo as the inverse) replays to the same scene:
// the session's events read back through the registry.
TEST(ScalpelBladeEdit, TheEventAndTheUndosEventReadBackToTheSameEdit) {
    Document document(bladeScene());
    const Scene start = document.scene();
    const ObjectId scalpel = meshId(start, 0), knife = meshId(start, 1);
    std::vector<nlohmann::json> events;
    document.addListener([&](const Command& command, CommandOrigin) { events.push_back(command.toJson(document.scene())); });
    ASSERT_TRUE(document.execute(std::make_unique<ChangeScalpelBlade>(scalpel, knife)));
    EXPECT_EQ(events.back(), nlohmann::json::parse(R"({"scalpel_path": "scalpel", "blade": "knife"})"));
    const Scene changed = document.scene();
    document.undo();
    // The undo: the path back on the scalpel, both poses as they were, given.
    EXPECT_EQ(events.back()["scalpel_path"], "knife");
    EXPECT_EQ(events.back()["blade"], "scalpel");
    EXPECT_TRUE(events.back().contains("blade_transform"));
    EXPECT_TRUE(events.back().contains("old_blade_transform"));
    Scene replayed = start;
    for (const nlohmann::json& event : events) {
        std::unique_ptr<Command> read = CommandRegistry::standard().fromJson(event, replayed, "s.jsonl: line 2");
        read->check(replayed);
        read->apply(replayed);
        if (&event == &events.front()) {
            EXPECT_TRUE(replayed == changed);
        }
    }
    EXPECT_TRUE(replayed == start);
}

TEST(ScalpelBladeEdit, RefusesWhatWouldBreakThePath) {
    Document document(bladeScene());
    const Scene& scene = document.scene();
    const ObjectId scalpel = meshId(scene, 0), knife = meshId(scene, 1), plate = meshId(scene, 2);
    auto refusal = [&](ObjectId from, ObjectId to) {
        try {
            ChangeScalpelBlade(from, to).check(scene);
        } catch (const std::invalid_argument& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(refusal(knife, scalpel).find("'knife' has no path"), std::string::npos) << refusal(knife, scalpel);
    EXPECT_NE(refusal(scalpel, plate).find("'plate' has a path of its own"), std::string::npos);
    EXPECT_NE(refusal(scalpel, scalpel).find("is the path's blade already"), std::string::npos);
    EXPECT_NE(refusal(scalpel, 9999).find("no mesh has the id 9999"), std::string::npos);
    // A path measured to the knife cannot have the knife for its blade.
    ScalpelPath toKnife = scene.scalpelPaths[1];
    toKnife.structure = {knife, std::nullopt};
    ASSERT_TRUE(document.execute(EditScalpelPath::set(toKnife)));
    EXPECT_NE(refusal(scalpel, knife).find("'knife' is the structure the path is measured to"), std::string::npos)
        << refusal(scalpel, knife);
    const Scene before = document.scene();
    EXPECT_THROW(document.execute(std::make_unique<ChangeScalpelBlade>(scalpel, knife)), std::invalid_argument);
    EXPECT_TRUE(document.scene() == before) << "a refused change changes nothing";
    // Session events naming what the scene lacks fail naming the key.
    auto readError = [&](const char* event) {
        try {
            CommandRegistry::standard().fromJson(nlohmann::json::parse(event), scene, "s.jsonl: line 4");
        } catch (const InputError& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(readError(R"({"scalpel_path": "scalpel", "blade": "sword"})").find("blade: no mesh named 'sword'"),
              std::string::npos) << readError(R"({"scalpel_path": "scalpel", "blade": "sword"})");
    EXPECT_NE(readError(R"({"scalpel_path": "scalpel", "blade_transform": [1]})").find("expected 'blade'"),
              std::string::npos);
    EXPECT_NE(readError(R"({"scalpel_path": "scalpel", "blade": "knife", "remove": true})").find("two commands"),
              std::string::npos) << readError(R"({"scalpel_path": "scalpel", "blade": "knife", "remove": true})");
}

// The changed path is saved with the plan under its new blade and read back equal.
TEST(ScalpelBladeEdit, ThePlanSavesThePathUnderItsNewBlade) {
    namespace fs = std::filesystem;
    const fs::path folder = dovetail::testing::sessionScratch("scalpel_blade_plan");
    Document document(bladeScene());
    ASSERT_TRUE(document.execute(
        std::make_unique<ChangeScalpelBlade>(meshId(document.scene(), 0), meshId(document.scene(), 1))));
    const std::string plan = (folder / "plan.json").string();
    savePlanFile(document.scene(), plan);
    Scene read = loadSceneFile(plan);
    ASSERT_EQ(read.scalpelPaths.size(), 2u);
    EXPECT_EQ(read.scalpelPaths, document.scene().scalpelPaths);
    EXPECT_EQ(read.scalpelPaths[1].mesh, read.meshes[1].id);
    EXPECT_EQ(read.meshes[1].transform, document.scene().meshes[1].transform);
}

// Recorded as `dovetail view --record` does and played back on the scene
// file: the blade changed, the new blade advanced, undone, redone.
TEST(ScalpelBladeEdit, ARecordedSessionReplaysTheBladeChange) {
    namespace fs = std::filesystem;
    const fs::path folder = dovetail::testing::sessionScratch("scalpel_blade");
    const std::string scenePath = dovetail::testing::writeText(folder / "scene.json", R"({
      "volumes": [{"name": "vessels", "procedural": {"kind": "sphere", "dims": [8, 8, 8]},
                   "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]]}}],
      "meshes": [{"name": "scalpel", "procedural": {"kind": "box", "size": [10, 1, 1]}},
                 {"name": "knife", "procedural": {"kind": "box", "size": [12, 2, 1]},
                  "transform": {"translate": [40, -3, 7], "rotate_deg": [0, 30, 0]}}],
      "scalpel_paths": [{"mesh": "scalpel", "entry": [0, 0, 30], "target": [0, 0, -10], "depth": 5}],
      "camera": {"eye": [0, 0, 50], "center": [0, 0, 0]}
    })");
    const std::string sessionPath = (folder / "s.jsonl").string();
    Document document(loadSceneFile(scenePath));
    const ObjectId scalpel = meshId(document.scene(), 0), knife = meshId(document.scene(), 1);
    double now = 0.0;
    {
        SessionRecorder recorder(document, sessionPath, scenePath, [&] { return now; });
        now = 0.5;
        document.execute(std::make_unique<ChangeScalpelBlade>(scalpel, knife));
        now = 1.0;
        document.execute(std::make_unique<SetScalpelDepth>(knife, 20.0));
        now = 1.5;
        document.undo();
        document.undo();
        now = 2.0;
        document.redo();
        EXPECT_EQ(recorder.eventsWritten(), 5u);
    }
    SessionFile session = readSessionFile(sessionPath);
    Document replayed(loadSceneFile(scenePath));
    SessionPlayer player(replayed, session);
    player.advanceTo(player.duration());
    EXPECT_EQ(player.applied(), 5u);
    EXPECT_TRUE(replayed.scene() == document.scene());
    EXPECT_EQ(replayed.scene().scalpelPaths.at(0).mesh, knife);
}
