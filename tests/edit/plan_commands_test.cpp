// The planning edits: landmark pairs and measurements added, moved and
// removed, and a registration applied, through the Document (undo, redo,
// gestures) and their JSON forms read back through the registry.
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "edit/command_registry.h"
#include "edit/document.h"
#include "edit/plan_commands.h"
#include "edit/scene_commands.h"
#include "scene/transform.h"
#include "tests/edit/edit_test_scene.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

LandmarkPair pair(const char* name, glm::dvec3 fixed, glm::dvec3 moving) { return {name, kPlate, fixed, moving}; }

std::unique_ptr<Command> addLandmark(LandmarkPair item, std::optional<size_t> at = std::nullopt) {
    return std::make_unique<EditLandmark>(PlanEdit::Add, std::move(item), at);
}

TEST(PlanCommands, LandmarksAreAddedMovedAndRemovedAsUndoSteps) {
    Document document(editTestScene());
    const Scene original = document.scene();
    EXPECT_TRUE(document.execute(addLandmark(pair("nasion", {1, 2, 3}, {0.5, 0, 0}))));
    EXPECT_TRUE(document.execute(addLandmark(pair("left tragus", {4, 5, 6}, {0, 0.5, 0}))));
    ASSERT_EQ(document.scene().plan.landmarks.size(), 2u);
    EXPECT_EQ(document.scene().plan.landmarks[1].fixed, glm::dvec3(4, 5, 6));

    EXPECT_TRUE(document.execute(
        std::make_unique<EditLandmark>(PlanEdit::Move, pair("nasion", {1, 2, 4}, {0.5, 0, 0}))));
    EXPECT_EQ(document.scene().plan.landmarks[0].fixed, glm::dvec3(1, 2, 4));
    EXPECT_EQ(document.undoName(), "Move landmark 'nasion'");

    // Removing the first and undoing puts it back where it was.
    const Scene beforeRemove = document.scene();
    EXPECT_TRUE(document.execute(std::make_unique<EditLandmark>(PlanEdit::Remove, pair("nasion", {}, {}))));
    ASSERT_EQ(document.scene().plan.landmarks.size(), 1u);
    EXPECT_EQ(document.scene().plan.landmarks[0].name, "left tragus");
    document.undo();
    EXPECT_EQ(document.scene(), beforeRemove);
    while (document.undo()) {
    }
    EXPECT_EQ(document.scene(), original);
    while (document.redo()) {
    }
    EXPECT_EQ(document.scene().plan.landmarks.size(), 1u);
}

TEST(PlanCommands, RefusesWhatAPlanCannotHold) {
    Document document(editTestScene());
    ASSERT_TRUE(document.execute(addLandmark(pair("nasion", {1, 2, 3}, {0, 0, 0}))));
    // A name taken, a name missing, an empty name, a missing mesh, a point beyond the world.
    EXPECT_THROW(document.execute(addLandmark(pair("nasion", {0, 0, 0}, {0, 0, 0}))), std::invalid_argument);
    EXPECT_THROW(document.execute(std::make_unique<EditLandmark>(PlanEdit::Move, pair("inion", {}, {}))),
                 std::invalid_argument);
    EXPECT_THROW(document.execute(std::make_unique<EditLandmark>(PlanEdit::Remove, pair("inion", {}, {}))),
                 std::invalid_argument);
    EXPECT_THROW(document.execute(addLandmark(pair("", {0, 0, 0}, {0, 0, 0}))), std::invalid_argument);
    // A move to another mesh (its JSON form has no mesh to say so).
    EXPECT_THROW(document.execute(std::make_unique<EditLandmark>(PlanEdit::Move, LandmarkPair{"nasion", kScrew, {}, {}})),
                 std::invalid_argument);
    EXPECT_THROW(document.execute(addLandmark({"orphan", 99, {0, 0, 0}, {0, 0, 0}})), std::invalid_argument);
    EXPECT_THROW(document.execute(addLandmark(pair("far", {1e300, 0, 0}, {0, 0, 0}))), std::invalid_argument);
    EXPECT_THROW(document.execute(std::make_unique<EditMeasurement>(
                     PlanEdit::Add, Measurement{"four", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}})),
                 std::invalid_argument);
    EXPECT_EQ(document.scene().plan.landmarks.size(), 1u);
    EXPECT_TRUE(document.scene().plan.measurements.empty());
}

TEST(PlanCommands, MovesInOneGestureAreOneStep) {
    Document document(editTestScene());
    ASSERT_TRUE(document.execute(std::make_unique<EditMeasurement>(PlanEdit::Add,
                                                                   Measurement{"gap", {{0, 0, 0}, {1, 0, 0}}})));
    document.beginGesture();
    for (double x = 2; x <= 5; ++x)
        document.execute(std::make_unique<EditMeasurement>(PlanEdit::Move, Measurement{"gap", {{0, 0, 0}, {x, 0, 0}}}));
    document.endGesture();
    EXPECT_EQ(document.undoCount(), 2u);
    EXPECT_EQ(document.scene().plan.measurements[0].points[1], glm::dvec3(5, 0, 0));
    document.undo();
    EXPECT_EQ(document.scene().plan.measurements[0].points[1], glm::dvec3(1, 0, 0));
}

// Every edit, undo and redo heard by a listener as JSON, read back through the
// registry and replayed on the first scene, gives the same scene: the session
// round trip, removals' undo (an add at the old position) included.
TEST(PlanCommands, JsonFormsReplayToTheSameScene) {
    Document document(editTestScene());
    std::vector<nlohmann::json> events;
    document.addListener([&](const Command& command, CommandOrigin) { events.push_back(command.toJson(document.scene())); });
    document.execute(addLandmark(pair("a", {1, 2, 3}, {0.5, 0, 0})));
    document.execute(addLandmark(pair("b", {4, 5, 6}, {0, 0.5, 0}), 0));
    document.execute(addLandmark(pair("c", {7, 8, 9}, {0, 0, 0.5})));
    document.execute(std::make_unique<EditLandmark>(PlanEdit::Move, pair("a", {1, 2, 3.25}, {0.5, 0.125, 0})));
    document.execute(std::make_unique<EditLandmark>(PlanEdit::Remove, pair("b", {}, {})));
    document.undo();
    document.execute(std::make_unique<EditMeasurement>(PlanEdit::Add,
                                                       Measurement{"angle", {{1, 0, 0}, {0, 0, 0}, {0, 1, 0}}}));
    document.execute(std::make_unique<EditMeasurement>(PlanEdit::Remove, Measurement{"angle", {}}));
    document.undo();
    document.execute(std::make_unique<SetMeshRegistration>(kPlate, composeTransform({1, 2, 3}, {0, 0, 30}, {1, 1, 1})));
    document.undo();
    document.redo();
    ASSERT_EQ(document.scene().plan.landmarks.size(), 3u);
    EXPECT_EQ(document.scene().plan.landmarks[0].name, "b");

    Document replayed(editTestScene());
    for (const nlohmann::json& event : events)
        replayed.execute(CommandRegistry::standard().fromJson(event, replayed.scene(), "session"));
    EXPECT_EQ(replayed.scene(), document.scene());
}

TEST(PlanCommands, RegistrationIsOneUndoStepSettingThePose) {
    Document document(editTestScene());
    const glm::dmat4 pose = composeTransform({10, -5, 3}, {20, 0, 45}, {1, 1, 1});
    ASSERT_TRUE(document.execute(std::make_unique<SetMeshPose>(kPlate, composeTransform({1, 0, 0}, {}, {1, 1, 1}))));
    document.beginGesture();
    ASSERT_TRUE(document.execute(std::make_unique<SetMeshRegistration>(kPlate, pose)));
    document.endGesture();
    EXPECT_EQ(document.undoName(), "Register 'plate'");
    EXPECT_EQ(document.scene().meshes[0].transform, pose);
    EXPECT_EQ(document.changes().object(kPlate), Change::Placement);
    document.undo();
    EXPECT_EQ(document.scene().meshes[0].transform, composeTransform({1, 0, 0}, {}, {1, 1, 1}));
    nlohmann::json event = SetMeshRegistration(kPlate, pose).toJson(document.scene());
    EXPECT_EQ(event["mesh"], "plate");
    EXPECT_EQ(event["registration"].size(), 16u);
}

TEST(PlanCommands, BadEventsNameTheKey) {
    Scene scene = editTestScene();
    auto message = [&](const char* text) {
        try {
            CommandRegistry::standard().fromJson(nlohmann::json::parse(text), scene, "s.jsonl: line 3");
        } catch (const std::exception& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message(R"({"landmark": "x", "add": {"mesh": "nope", "fixed": [0,0,0], "moving": [0,0,0]}})")
                  .find("add.mesh"),
              std::string::npos);
    EXPECT_NE(message(R"({"landmark": "x", "fixed": [0,0,0]})").find("no landmark named 'x'"), std::string::npos);
    EXPECT_NE(message(R"({"measurement": "m", "add": {"points": [[0,0,0]]}})").find("add.points"),
              std::string::npos);
}

}  // namespace

namespace {

TEST(PlanCommands, RenameIsOneStepKeepingThePointsAndPlaceAndReplays) {
    Document document(editTestScene());
    std::vector<nlohmann::json> events;
    document.addListener([&](const Command& command, CommandOrigin) { events.push_back(command.toJson(document.scene())); });
    document.execute(addLandmark(pair("a", {1, 2, 3}, {0.5, 0, 0})));
    document.execute(addLandmark(pair("b", {4, 5, 6}, {0, 0.5, 0})));
    const LandmarkPair before = document.scene().plan.landmarks[0];
    ASSERT_TRUE(document.execute(std::make_unique<RenameLandmark>("a", "nasion")));
    EXPECT_EQ(document.undoCount(), 3u);
    const LandmarkPair& renamed = document.scene().plan.landmarks[0];
    EXPECT_EQ(renamed.name, "nasion");
    EXPECT_EQ(renamed.fixed, before.fixed);
    EXPECT_EQ(renamed.moving, before.moving);
    // A name taken, or empty, is refused; the same name changes nothing.
    EXPECT_THROW(document.execute(std::make_unique<RenameLandmark>("nasion", "b")), std::invalid_argument);
    EXPECT_THROW(document.execute(std::make_unique<RenameLandmark>("nasion", "")), std::invalid_argument);
    EXPECT_THROW(document.execute(std::make_unique<RenameLandmark>("gone", "c")), std::invalid_argument);
    EXPECT_FALSE(document.execute(std::make_unique<RenameLandmark>("nasion", "nasion")));
    document.undo();
    EXPECT_EQ(document.scene().plan.landmarks[0], before);
    document.redo();
    document.execute(std::make_unique<EditMeasurement>(PlanEdit::Add, Measurement{"gap", {{0, 0, 0}, {1, 0, 0}}}));
    document.execute(std::make_unique<RenameMeasurement>("gap", "plate gap"));
    EXPECT_EQ(document.scene().plan.measurements[0].name, "plate gap");
    document.undo();  // heard as the inverse rename
    Document replayed(editTestScene());
    for (const nlohmann::json& event : events)
        replayed.execute(CommandRegistry::standard().fromJson(event, replayed.scene(), "session"));
    EXPECT_EQ(replayed.scene(), document.scene());
    EXPECT_EQ(replayed.scene().plan.measurements[0].name, "gap");
}

}  // namespace
