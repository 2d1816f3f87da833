// The clearance set-ups as one undoable edit (edit/clearance_setups_command.h):
// added, banded and removed through the Document, undone, its JSON form read
// back to the same set-ups, bad references refused.
#include <gtest/gtest.h>

#include "edit/clearance_setups_command.h"
#include "edit/command_registry.h"
#include "edit/document.h"
#include "io/input_error.h"
#include "io/scene_file.h"

using namespace dovetail;

namespace {

Scene twoMeshesAndAVolume() {
    return parseSceneText(R"({
      "volumes": [{"name": "bone", "procedural": {"kind": "sphere", "dims": [8, 8, 8]},
                   "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]]}}],
      "meshes": [{"name": "plate", "procedural": {"kind": "box", "size": [4, 3, 1]}},
                 {"name": "screw", "procedural": {"kind": "box", "size": [1, 1, 5]}}],
      "camera": {"eye": [0, 0, 50], "center": [0, 0, 0]}
    })",
                          "clearances.json", "");
}

}  // namespace

TEST(SetClearances, AddEditRemoveAreUndoSteps) {
    Document document(twoMeshesAndAVolume());
    const Scene& scene = document.scene();
    ClearanceSetup toBone{scene.meshes[0].id, {scene.volumes[0].id, 0.5}, {}};
    ClearanceSetup toScrew{scene.meshes[0].id, {scene.meshes[1].id, std::nullopt}, {1.0, 3.0}};
    ASSERT_TRUE(document.execute(std::make_unique<SetClearances>(std::vector{toBone})));
    EXPECT_EQ(document.undoName(), "Add clearance");
    ASSERT_TRUE(document.execute(std::make_unique<SetClearances>(std::vector{toBone, toScrew})));
    EXPECT_EQ(scene.clearances, (std::vector{toBone, toScrew}));
    // The colours change: the measured mesh's appearance is reported.
    EXPECT_TRUE(contains(document.changes().object(scene.meshes[0].id), Change::Appearance));
    EXPECT_FALSE(document.execute(std::make_unique<SetClearances>(std::vector{toBone, toScrew})));  // no-op
    EXPECT_EQ(document.undoName(), "Add clearance");
    document.undo();
    EXPECT_EQ(scene.clearances, std::vector{toBone});
    document.undo();
    EXPECT_TRUE(scene.clearances.empty());
    document.redo();
    EXPECT_EQ(scene.clearances, std::vector{toBone});
}

TEST(SetClearances, JsonFormReadsBackAsTheSameSetups) {
    Scene scene = twoMeshesAndAVolume();
    ClearanceSetup toBone{scene.meshes[0].id, {scene.volumes[0].id, 300.0}, {1.5, 4.0}};
    ClearanceSetup toScrew{scene.meshes[1].id, {scene.meshes[0].id, std::nullopt}, {}};
    SetClearances command({toBone, toScrew});
    nlohmann::json event = command.toJson(scene);
    EXPECT_EQ(event["clearances"][0]["mesh"], "plate");
    EXPECT_EQ(event["clearances"][0]["volume"], "bone");
    EXPECT_EQ(event["clearances"][1]["to_mesh"], "plate");
    std::unique_ptr<Command> read = CommandRegistry::standard().fromJson(event, scene, "test");
    auto* setups = dynamic_cast<SetClearances*>(read.get());
    ASSERT_NE(setups, nullptr);
    EXPECT_EQ(setups->setups(), (std::vector{toBone, toScrew}));
    // A name the scene lacks is refused, naming it.
    event["clearances"][0]["volume"] = "nerve";
    try {
        CommandRegistry::standard().fromJson(event, scene, "s.jsonl: line 2");
        FAIL() << "read a clearance to a volume the scene lacks";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("nerve"), std::string::npos) << error.what();
    }
}

TEST(SetClearances, ChecksItsReferencesAndBands) {
    Document document(twoMeshesAndAVolume());
    const Scene& scene = document.scene();
    EXPECT_THROW(document.execute(std::make_unique<SetClearances>(
                     std::vector{ClearanceSetup{99, {scene.volumes[0].id, 0.5}, {}}})),
                 std::invalid_argument);
    EXPECT_THROW(document.execute(std::make_unique<SetClearances>(
                     std::vector{ClearanceSetup{scene.meshes[0].id, {scene.meshes[0].id, std::nullopt}, {}}})),
                 std::invalid_argument);  // a mesh to itself
    EXPECT_THROW(document.execute(std::make_unique<SetClearances>(
                     std::vector{ClearanceSetup{scene.meshes[0].id, {scene.volumes[0].id, 0.5}, {5.0, 2.0}}})),
                 std::invalid_argument);  // amber below red
    EXPECT_TRUE(scene.clearances.empty());
    EXPECT_EQ(document.undoCount(), 0u);
}
