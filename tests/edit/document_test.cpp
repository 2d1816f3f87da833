// The Document's history (undo, redo, gestures, the saved position), its
// change report and its listeners.
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "edit/command_registry.h"
#include "edit/document.h"
#include "edit/scene_commands.h"
#include "scene/transform.h"
#include "tests/edit/edit_test_scene.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

glm::dmat4 moved(double x) { return composeTransform({x, 0, 0}, {0, 0, 0}, {1, 1, 1}); }
std::unique_ptr<Command> move(ObjectId mesh, double x) { return std::make_unique<SetMeshPose>(mesh, moved(x)); }
double xOf(const Document& document, size_t mesh) { return document.scene().meshes[mesh].transform[3].x; }

Camera cameraAt(double z) {
    Camera camera;
    camera.eye = {0, 0, z};
    return camera;
}

TEST(Document, UndoAndRedoWalkTheHistoryExactly) {
    Document document(editTestScene());
    const Scene original = document.scene();
    EXPECT_FALSE(document.canUndo());
    EXPECT_FALSE(document.undo());
    ASSERT_TRUE(document.execute(move(kPlate, 10)));
    ASSERT_TRUE(document.execute(std::make_unique<SetVolumeOpacityScale>(kCt, 0.25)));
    const Scene edited = document.scene();
    EXPECT_EQ(document.undoCount(), 2u);
    EXPECT_EQ(document.undoName(), "Opacity of 'ct'");
    ASSERT_TRUE(document.undo());
    EXPECT_EQ(document.scene().volumes[0].opacityScale, 1.0);
    EXPECT_EQ(document.redoName(), "Opacity of 'ct'");
    EXPECT_EQ(document.undoName(), "Move 'plate'");
    ASSERT_TRUE(document.undo());
    EXPECT_EQ(document.scene(), original);
    EXPECT_FALSE(document.undo());
    ASSERT_TRUE(document.redo());
    ASSERT_TRUE(document.redo());
    EXPECT_FALSE(document.redo());
    EXPECT_EQ(document.scene(), edited);
}

TEST(Document, ANewCommandClearsRedo) {
    Document document(editTestScene());
    document.execute(move(kPlate, 1));
    document.execute(move(kPlate, 2));
    document.undo();
    EXPECT_TRUE(document.canRedo());
    document.execute(move(kScrew, 3));
    EXPECT_FALSE(document.canRedo());
    EXPECT_EQ(document.undoCount(), 2u);
    document.undo();
    document.undo();
    EXPECT_EQ(xOf(document, 0), 0.0);
    EXPECT_EQ(xOf(document, 1), 0.0);
}

TEST(Document, ModifiedUntilUndoneBackToTheSavedStep) {
    Document document(editTestScene());
    EXPECT_FALSE(document.isModified());
    document.execute(move(kPlate, 1));
    EXPECT_TRUE(document.isModified());
    document.undo();
    EXPECT_FALSE(document.isModified());
    document.redo();
    document.execute(move(kPlate, 2));
    document.markSaved();
    EXPECT_FALSE(document.isModified());
    document.undo();
    EXPECT_TRUE(document.isModified());
    document.redo();
    EXPECT_FALSE(document.isModified());
    // Saved at step 2, back to step 1, then a new step 2: the saved one is gone.
    document.undo();
    document.execute(move(kPlate, 5));
    EXPECT_TRUE(document.isModified());
    document.undo();
    EXPECT_TRUE(document.isModified());
    document.undo();
    EXPECT_TRUE(document.isModified());
}

TEST(Document, ADragInOneGestureIsOneUndoStep) {
    Document document(editTestScene());
    document.beginGesture();
    for (double x : {1.0, 2.0, 3.0}) document.execute(move(kPlate, x));
    document.endGesture();
    EXPECT_EQ(document.undoCount(), 1u);
    EXPECT_EQ(xOf(document, 0), 3.0);
    document.undo();
    EXPECT_EQ(xOf(document, 0), 0.0);
    EXPECT_FALSE(document.canUndo());
    document.redo();
    EXPECT_EQ(xOf(document, 0), 3.0);
}

TEST(Document, NoMergeAcrossGesturesNorOutsideOne) {
    Document document(editTestScene());
    for (int gesture = 0; gesture < 2; ++gesture) {
        document.beginGesture();
        document.execute(move(kPlate, 1.0 + gesture));
        document.endGesture();
    }
    EXPECT_EQ(document.undoCount(), 2u);
    document.execute(move(kPlate, 7));
    document.execute(move(kPlate, 8));
    EXPECT_EQ(document.undoCount(), 4u);
    document.undo();
    EXPECT_EQ(xOf(document, 0), 7.0);
}

TEST(Document, InAGestureOnlyConsecutiveCommandsOfOneKindOnOneObjectMerge) {
    Document document(editTestScene());
    document.beginGesture();
    document.execute(move(kPlate, 1));
    document.execute(move(kPlate, 2));                                // merges
    document.execute(move(kScrew, 3));                                // another object
    document.execute(std::make_unique<SetMeshVisibility>(kScrew, false));  // another kind
    document.execute(move(kScrew, 4));                                // not consecutive with the screw's move
    document.execute(std::make_unique<SetCamera>(cameraAt(80)));      // no undo step: the moves stay consecutive
    document.execute(move(kScrew, 5));                                // merges
    document.endGesture();
    EXPECT_EQ(document.undoCount(), 4u);
    document.undo();
    EXPECT_EQ(xOf(document, 1), 3.0);
    document.undo();
    EXPECT_TRUE(document.scene().meshes[1].visible);
    document.undo();
    EXPECT_EQ(xOf(document, 1), 0.0);
    EXPECT_EQ(xOf(document, 0), 2.0);
    document.undo();
    EXPECT_EQ(xOf(document, 0), 0.0);
}

TEST(Document, AnUndoInsideAGestureEndsTheMerging) {
    Document document(editTestScene());
    document.execute(move(kPlate, 1));
    document.beginGesture();
    document.undo();
    document.execute(move(kPlate, 2));  // must not merge into the undone step (nor into anything before)
    document.execute(move(kPlate, 3));
    document.endGesture();
    EXPECT_EQ(document.undoCount(), 1u);
    document.undo();
    EXPECT_EQ(xOf(document, 0), 0.0);
}

TEST(Document, MergingIntoTheSavedStepLeavesTheDocumentModified) {
    Document document(editTestScene());
    document.beginGesture();
    document.execute(move(kPlate, 1));
    document.markSaved();
    document.execute(move(kPlate, 2));
    document.endGesture();
    EXPECT_TRUE(document.isModified());
    document.undo();
    EXPECT_TRUE(document.isModified());  // x = 0, not the saved x = 1
}

// Esc during a drag: the gesture is undone and forgotten, so no redo step
// brings the cancelled drag back and what was redoable before stays dropped.
TEST(Document, ACancelledGestureLeavesNoStep) {
    Document document(editTestScene());
    document.execute(move(kPlate, 1));
    document.markSaved();
    document.beginGesture();
    document.execute(move(kPlate, 2));
    document.execute(move(kPlate, 3));
    std::vector<std::string> heard;
    document.addListener([&](const Command& command, CommandOrigin origin) {
        heard.push_back(command.toJson(document.scene()).dump() + (origin == CommandOrigin::Undone ? " undone" : ""));
    });
    document.clearChanges();
    EXPECT_TRUE(document.cancelGesture());
    EXPECT_FALSE(document.gestureOpen());
    EXPECT_EQ(xOf(document, 0), 1.0);
    EXPECT_EQ(document.undoCount(), 1u);
    EXPECT_EQ(document.redoCount(), 0u);
    EXPECT_FALSE(document.isModified());
    EXPECT_EQ(document.changes().object(kPlate), Change::Placement);
    ASSERT_EQ(heard.size(), 1u);
    EXPECT_NE(heard[0].find(" undone"), std::string::npos);
    // A gesture that executed nothing cancels nothing: the step before it stays.
    document.beginGesture();
    EXPECT_FALSE(document.cancelGesture());
    EXPECT_EQ(document.undoCount(), 1u);
    EXPECT_EQ(xOf(document, 0), 1.0);
    EXPECT_THROW(document.cancelGesture(), std::logic_error);
}

TEST(Document, GesturesMustPair) {
    Document document(editTestScene());
    EXPECT_THROW(document.endGesture(), std::logic_error);
    document.beginGesture();
    EXPECT_TRUE(document.gestureOpen());
    EXPECT_THROW(document.beginGesture(), std::logic_error);
    document.endGesture();
    EXPECT_FALSE(document.gestureOpen());
}

TEST(Document, CameraChangesAreNoUndoStepsUnlessAsked) {
    Document document(editTestScene());
    document.execute(move(kPlate, 1));
    EXPECT_TRUE(document.execute(std::make_unique<SetCamera>(cameraAt(70))));
    EXPECT_EQ(document.scene().camera.eye.z, 70.0);
    EXPECT_EQ(document.undoCount(), 1u);
    document.undo();  // the move, not the camera
    EXPECT_EQ(document.scene().camera.eye.z, 70.0);
    EXPECT_FALSE(document.isModified());
    EXPECT_TRUE(document.canRedo());  // a view change keeps the redo steps
    auto undoable = std::make_unique<SetCamera>(cameraAt(90));
    undoable->setUndoStep(true);
    document.execute(std::move(undoable));
    EXPECT_EQ(document.undoName(), "Camera");
    document.undo();
    EXPECT_EQ(document.scene().camera.eye.z, 70.0);
}

TEST(Document, ANoOpChangesNothingAndIsNotHeard) {
    Document document(editTestScene());
    int heard = 0;
    document.addListener([&](const Command&, CommandOrigin) { ++heard; });
    EXPECT_FALSE(document.execute(move(kPlate, 0)));  // its pose already
    EXPECT_FALSE(document.canUndo());
    EXPECT_EQ(heard, 0);
    EXPECT_TRUE(document.changes().empty());
}

TEST(Document, ARefusedCommandChangesNothing) {
    Document document(editTestScene());
    const Scene original = document.scene();
    EXPECT_THROW(document.execute(move(99, 1)), std::invalid_argument);
    EXPECT_THROW(document.execute(std::make_unique<SetVolumeOpacityScale>(kCt, -2.0)), std::invalid_argument);
    EXPECT_EQ(document.scene(), original);
    EXPECT_FALSE(document.canUndo());
    EXPECT_TRUE(document.changes().empty());
}

TEST(Document, ObjectsWithoutIdsGetUniqueOnes) {
    Scene scene;
    scene.volumes.resize(2);
    scene.meshes.resize(2);
    scene.meshes[0].id = 5;
    Document document(std::move(scene));
    EXPECT_EQ(document.scene().volumes[0].id, 6u);
    EXPECT_EQ(document.scene().volumes[1].id, 7u);
    EXPECT_EQ(document.scene().meshes[0].id, 5u);
    EXPECT_EQ(document.scene().meshes[1].id, 8u);
}

TEST(ChangeReport, CollectsFlagsPerObjectUntilCleared) {
    Document document(editTestScene());
    document.execute(move(kPlate, 1));
    document.execute(std::make_unique<SetMeshAppearance>(kPlate, MeshAppearance{{0, 0, 1, 0.5f}, true}));
    document.execute(std::make_unique<SetVolumeTransferFunction>(kCt, TransferFunction{{{0.0, {1, 1, 1, 0.5}}}, 1.0}));
    const ChangeReport& changes = document.changes();
    EXPECT_EQ(changes.object(kPlate), Change::Placement | Change::Appearance);
    EXPECT_EQ(changes.object(kCt), Change::TransferFunction);
    EXPECT_EQ(changes.object(kScrew), Change::None);
    EXPECT_EQ(changes.objects().size(), 2u);
    EXPECT_FALSE(changes.camera());
    EXPECT_FALSE(changes.renderSettings());
    EXPECT_TRUE(contains(changes.object(kPlate), Change::Placement));
    EXPECT_FALSE(contains(changes.object(kPlate), Change::Visibility));
    document.clearChanges();
    EXPECT_TRUE(document.changes().empty());
}

TEST(ChangeReport, UndoAndRedoReportWhatTheCommandReports) {
    Document document(editTestScene());
    document.execute(std::make_unique<SetVolumeVisibility>(kMr, false));
    document.execute(std::make_unique<SetRenderSettings>(RenderSettings{.slices = 64}));
    ChangeReport executed = document.changes();
    document.clearChanges();
    document.undo();
    document.undo();
    EXPECT_EQ(document.changes(), executed);
    document.clearChanges();
    document.redo();
    document.redo();
    EXPECT_EQ(document.changes(), executed);
    EXPECT_EQ(executed.object(kMr), Change::Visibility);
    EXPECT_TRUE(executed.renderSettings());
}

TEST(ChangeReport, CameraChangesAreReported) {
    Document document(editTestScene());
    document.execute(std::make_unique<SetCamera>(cameraAt(60)));
    EXPECT_TRUE(document.changes().camera());
    EXPECT_TRUE(document.changes().objects().empty());
}

TEST(DocumentListeners, HearEachCommandAsAppliedAndUndoAsItsInverse) {
    Document document(editTestScene());
    std::vector<std::pair<std::string, CommandOrigin>> heard;
    auto id = document.addListener([&](const Command& command, CommandOrigin origin) {
        heard.emplace_back(command.toJson(document.scene()).dump(), origin);
    });
    document.execute(std::make_unique<SetMeshVisibility>(kScrew, false));
    document.undo();
    document.redo();
    ASSERT_EQ(heard.size(), 3u);
    EXPECT_EQ(heard[0].first, R"({"mesh":"screw","visible":false})");
    EXPECT_EQ(heard[0].second, CommandOrigin::Executed);
    EXPECT_EQ(heard[1].first, R"({"mesh":"screw","visible":true})");  // what the undo set
    EXPECT_EQ(heard[1].second, CommandOrigin::Undone);
    EXPECT_EQ(heard[2].first, R"({"mesh":"screw","visible":false})");
    EXPECT_EQ(heard[2].second, CommandOrigin::Redone);
    document.removeListener(id);
    document.undo();
    EXPECT_EQ(heard.size(), 3u);
}

// A recorder hooked to the listener writes one event per call; replaying the
// events as plain commands on the scene as loaded gives the document's scene,
// whatever undo, redo and merging did in between.
TEST(DocumentListeners, RecordedEventsReplayToTheSameScene) {
    const Scene original = editTestScene();
    Document document(original);
    std::vector<std::string> lines;
    document.addListener([&](const Command& command, CommandOrigin) {
        lines.push_back(command.toJson(document.scene()).dump());
    });
    document.beginGesture();
    for (double x : {1.5, 2.5, 3.5}) document.execute(move(kPlate, x));
    document.endGesture();
    document.execute(std::make_unique<SetCamera>(cameraAt(42)));
    document.execute(std::make_unique<SetVolumeOpacityScale>(kCt, 0.125));
    document.execute(std::make_unique<SetMeshAppearance>(kScrew, MeshAppearance{{0.3f, 0.6f, 0.9f, 0.4f}, true}));
    document.undo();
    document.undo();
    document.redo();
    document.execute(std::make_unique<SetRenderSettings>(RenderSettings{.slices = 100}));
    document.undo();
    ASSERT_EQ(lines.size(), 11u);  // one per execute, undo and redo

    Scene replayed = original;
    for (size_t i = 0; i < lines.size(); ++i) {
        auto command = CommandRegistry::standard().fromJson(nlohmann::json::parse(lines[i]), replayed,
                                                            "line " + std::to_string(i + 2));
        command->apply(replayed);
    }
    EXPECT_EQ(replayed, document.scene());
    EXPECT_EQ(replayed.volumes[0].opacityScale, 0.125);
    EXPECT_EQ(replayed.meshes[1].color, original.meshes[1].color);
}

}  // namespace
