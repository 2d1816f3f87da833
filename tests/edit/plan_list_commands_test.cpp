// The plan lists set whole (landmarks, measurements, scalpel paths): one
// undo step each, their events read back through the registry to the same
// lists, refusals naming the list; and the recorder's starting state, which
// now carries them with the clearances: a plan opened and edited before
// Record replays from its own state to the same scene.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "edit/clearance_setups_command.h"
#include "edit/command_registry.h"
#include "edit/document.h"
#include "edit/plan_commands.h"
#include "edit/plan_list_commands.h"
#include "edit/scalpel_path_command.h"
#include "edit/scene_commands.h"
#include "edit/session_player.h"
#include "edit/session_recorder.h"
#include "io/input_error.h"
#include "io/scene_file.h"
#include "io/session_file.h"
#include "tests/edit/session_test_files.h"
#include "tests/io/scene_difference.h"

using namespace dovetail;
using namespace dovetail::testing;
namespace fs = std::filesystem;

namespace {

// A plan with every planning list: a path, a clearance, two pairs, a distance.
const char* const kPlanText = R"({
  "volumes": [{"name": "ct", "procedural": {"kind": "box", "dims": [4, 4, 4]},
               "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]]}}],
  "meshes": [{"name": "plate", "procedural": {"kind": "box", "size": [4, 3, 1]}},
             {"name": "scalpel", "procedural": {"kind": "box", "size": [10, 1, 1]}},
             {"name": "pin", "procedural": {"kind": "box", "size": [1, 1, 6]}}],
  "camera": {"eye": [0, 0, 50], "center": [0, 0, 0]},
  "clearances": [{"mesh": "plate", "volume": "ct", "threshold": 0.5, "bands": {"red_below": 1, "amber_below": 3}}],
  "scalpel_paths": [{"mesh": "scalpel", "entry": [0, 0, 30], "target": [0, 0, -10], "depth": 5, "margin": 2,
                     "volume": "ct", "threshold": 0.5, "profile_samples": 16}],
  "landmarks": [{"name": "nasion", "mesh": "plate", "fixed": [1, 2, 3], "moving": [0, 0, 0.5]},
                {"name": "L2", "mesh": "plate", "fixed": [4, 5, 6], "moving": [2, 1.5, 0.5]}],
  "measurements": [{"name": "gap", "points": [[0, 0, 0], [3, 4, 0]]}]
})";

Scene plan() { return parseSceneText(kPlanText, "plan.json", "."); }

// The command an event names, applied as a session player applies it.
void replay(const nlohmann::json& event, Scene& scene) {
    std::unique_ptr<Command> read = CommandRegistry::standard().fromJson(event, scene, "s.jsonl: line 2");
    read->check(scene);
    read->apply(scene);
}

// Edits of every planning list: what a user did after opening the plan.
void editEveryList(Document& document) {
    const Scene& scene = document.scene();
    const ObjectId plate = scene.meshes[0].id, scalpel = scene.meshes[1].id, pin = scene.meshes[2].id;
    LandmarkPair moved = scene.plan.landmarks[1];
    moved.fixed = {4.5, 5.25, 6.125};
    document.execute(std::make_unique<EditLandmark>(PlanEdit::Move, moved));
    document.execute(std::make_unique<EditLandmark>(PlanEdit::Remove, scene.plan.landmarks[0]));
    document.execute(std::make_unique<EditLandmark>(PlanEdit::Add, LandmarkPair{"L3", pin, {7, 8, 9}, {0, 0, 3}}));
    document.execute(std::make_unique<EditMeasurement>(PlanEdit::Add, Measurement{"tilt", {{1, 0, 0}, {0, 0, 0}, {0, 1, 1}}}));
    ScalpelPath path = scene.scalpelPaths[0];
    path.target = {2, 1, -10};
    path.depth = 7.5;
    document.execute(EditScalpelPath::set(path));
    ScalpelPath pinPath;
    pinPath.mesh = pin;
    pinPath.entry = {5, 5, 20};
    pinPath.target = {5, 5, 0};
    document.execute(EditScalpelPath::set(pinPath));
    std::vector<ClearanceSetup> setups = scene.clearances;
    setups[0].bands.amberBelow = 4.0;
    setups.push_back({scalpel, {plate, std::nullopt}, {}});
    document.execute(std::make_unique<SetClearances>(setups));
}

}  // namespace

TEST(PlanListEdit, EachListSetWholeIsOneUndoStepAndItsEventReadsBack) {
    Document document(plan());
    const Scene before = document.scene();
    Document edited(plan());
    editEveryList(edited);
    const Scene& target = edited.scene();
    ASSERT_NE(target.plan.landmarks, before.plan.landmarks);
    ASSERT_NE(target.plan.measurements, before.plan.measurements);
    ASSERT_NE(target.scalpelPaths, before.scalpelPaths);
    std::vector<std::unique_ptr<Command>> commands;
    commands.push_back(std::make_unique<SetLandmarks>(target.plan.landmarks));
    commands.push_back(std::make_unique<SetMeasurements>(target.plan.measurements));
    commands.push_back(std::make_unique<SetScalpelPaths>(target.scalpelPaths));
    Scene replayed = before;
    for (auto& command : commands) {
        const nlohmann::json event = command->toJson(document.scene());
        const size_t steps = document.undoCount();
        ASSERT_TRUE(document.execute(std::move(command)));
        EXPECT_EQ(document.undoCount(), steps + 1) << event.dump();
        replay(event, replayed);
        EXPECT_TRUE(replayed == document.scene()) << event.dump();
    }
    EXPECT_EQ(document.scene().plan, target.plan);
    EXPECT_EQ(document.scene().scalpelPaths, target.scalpelPaths);
    // Setting the paths moves no blade (the recorded state gives poses in their own events).
    EXPECT_EQ(document.scene().meshes[1].transform, before.meshes[1].transform);
    // Its event is the plan's own list.
    const nlohmann::json event = SetMeasurements(target.plan.measurements).toJson(target);
    EXPECT_EQ(event["measurements"][1]["name"], "tilt");
    EXPECT_EQ(event["measurements"][1]["points"].size(), 3u);
    while (document.undo()) {}
    EXPECT_TRUE(document.scene() == before);
    EXPECT_FALSE(document.isModified());
}

TEST(PlanListEdit, RefusesListsAPlanCouldNotHold) {
    const Scene scene = plan();
    auto refusal = [&](const Command& command) {
        try {
            command.check(scene);
        } catch (const std::invalid_argument& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    std::vector<LandmarkPair> twice = scene.plan.landmarks;
    twice[1].name = twice[0].name;
    EXPECT_NE(refusal(SetLandmarks(twice)).find("the name 'nasion' is already used in landmarks"), std::string::npos)
        << refusal(SetLandmarks(twice));
    std::vector<LandmarkPair> lost = scene.plan.landmarks;
    lost[0].mesh = 9999;
    EXPECT_NE(refusal(SetLandmarks(lost)).find("landmarks: no mesh has the id 9999"), std::string::npos);
    std::vector<ScalpelPath> paths = scene.scalpelPaths;
    paths.push_back(paths[0]);
    EXPECT_NE(refusal(SetScalpelPaths(paths)).find("already has a path"), std::string::npos)
        << refusal(SetScalpelPaths(paths));
    paths.pop_back();
    paths[0].structure.object = 777;
    EXPECT_NE(refusal(SetScalpelPaths(paths)).find("no volume has the id 777"), std::string::npos);
    std::vector<Measurement> one{{"m", {{0, 0, 0}}}};
    EXPECT_NE(refusal(SetMeasurements(one)).find("expected 2 points"), std::string::npos) << refusal(SetMeasurements(one));
    // Events naming what the scene lacks fail naming the list's path.
    try {
        CommandRegistry::standard().fromJson(
            nlohmann::json::parse(R"({"landmarks": [{"name": "a", "mesh": "jaw", "fixed": [0, 0, 0], "moving": [0, 0, 0]}]})"),
            scene, "s.jsonl: line 3");
        FAIL() << "read a landmark of a mesh the scene lacks";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("s.jsonl: line 3"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("no mesh named 'jaw'"), std::string::npos) << error.what();
    }
}

// The recorder's starting state (Record in the viewer's panel) after a plan
// with every list was opened and edited: replayed from the plan file, the
// state at t = 0 is the document's, list by list.
TEST(PlanListEdit, TheRecordedStartingStateCarriesEveryPlanningList) {
    const fs::path folder = sessionScratch("plan_lists_state");
    const std::string planPath = writeText(folder / "plan.json", kPlanText);
    const std::string sessionPath = (folder / "s.jsonl").string();
    Document document(loadSceneFile(planPath));
    editEveryList(document);
    { SessionRecorder recorder(document, sessionPath, planPath, [] { return 0.0; }, true); }
    Document replayed(loadSceneFile(planPath));
    SessionPlayer player(replayed, readSessionFile(sessionPath));
    player.advanceTo(0.0);
    EXPECT_EQ(replayed.scene().clearances, document.scene().clearances);
    EXPECT_EQ(replayed.scene().scalpelPaths, document.scene().scalpelPaths);
    EXPECT_EQ(replayed.scene().plan.landmarks, document.scene().plan.landmarks);
    EXPECT_EQ(replayed.scene().plan.measurements, document.scene().plan.measurements);
    EXPECT_EQ(sceneDifference(replayed.scene(), document.scene()), "");
}
