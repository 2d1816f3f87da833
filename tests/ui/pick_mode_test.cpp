// Placing plan points by clicking, without a window: pixel -> ray -> pick ->
// command through the document, on the analytic scene of landmark_scene.h
// (every picked point known in closed form); the landmark panel's figures,
// refusals and Register; the planning part of the viewer's state.
#include <gtest/gtest.h>

#include <cmath>

#include "edit/document.h"
#include "edit/plan_commands.h"
#include "io/scene_file.h"
#include "planning/measurements.h"
#include "scene/scene_objects.h"
#include "tests/ui/landmark_scene.h"
#include "ui/landmark_registration.h"
#include "ui/pick_mode.h"
#include "ui/planning_state.h"

namespace dovetail {
namespace {

using test::implantLocal;
using test::implantPoint;
using test::patientPoint;

// Picks of a homogeneous medium and of a plane are exact up to rounding
// (picking_test.cpp: ~1e-14 mm); rays start 300 mm away.
constexpr double kPickTolerance = 1e-9;

class PickModeTest : public ::testing::Test {
protected:
    PickModeTest() : document(parseSceneText(test::kLandmarkScene, "landmark scene", ".")) {}
    ScreenView view() const { return {document.scene().camera, test::kLandmarkView, test::kLandmarkView}; }
    glm::dvec2 pixelOf(const glm::dvec3& world) const { return view().project(world).pixel; }
    ObjectId implant() const { return document.scene().meshes.at(0).id; }
    // A click where `world` is seen; executes what it places.
    PickOutcome click(const glm::dvec3& world) {
        PickOutcome outcome = pick.click(document.scene(), view(), pixelOf(world));
        executed = outcome.command && document.execute(std::move(outcome.command));
        return outcome;
    }
    // A pair placed by its two clicks: above (x, y) on the patient, then on the implant.
    void placePair(double x, double y) {
        ASSERT_FALSE(click(patientPoint(x, y)).command);
        ASSERT_EQ(pick.pending().size(), 1u) << pick.message();
        click(implantPoint(x, y));
        ASSERT_TRUE(executed) << pick.message();
    }
    Document document;
    PickMode pick;
    bool executed = false;
};

TEST_F(PickModeTest, ALandmarkIsThePatientsPointThenTheMeshsOneCommandUndone) {
    pick.start(PickTool::Landmark, implant());
    EXPECT_EQ(pick.options().meshes, false);
    EXPECT_EQ(pick.options().volumes, true);
    PickOutcome first = click(patientPoint(20, 40));
    EXPECT_EQ(first.pick.kind, PickedKind::Volume);
    EXPECT_FALSE(first.command) << "half a pair is not placed in the plan";
    ASSERT_EQ(pick.pending().size(), 1u);
    EXPECT_NEAR(glm::length(pick.pending()[0] - patientPoint(20, 40)), 0.0, kPickTolerance);
    EXPECT_TRUE(document.scene().plan.landmarks.empty());
    // The moving side: on the implant, in its own frame.
    EXPECT_EQ(pick.options().meshes, true);
    EXPECT_EQ(pick.options().volumes, false);
    PickOutcome second = click(implantPoint(20, 40));
    EXPECT_EQ(second.pick.kind, PickedKind::Mesh);
    ASSERT_TRUE(executed);
    ASSERT_EQ(document.scene().plan.landmarks.size(), 1u);
    const LandmarkPair& pair = document.scene().plan.landmarks[0];
    EXPECT_EQ(pair.name, "L1");
    EXPECT_EQ(pair.mesh, implant());
    EXPECT_NEAR(glm::length(pair.fixed - patientPoint(20, 40)), 0.0, kPickTolerance);
    EXPECT_NEAR(glm::length(pair.moving - implantLocal(20, 40)), 0.0, kPickTolerance);
    EXPECT_TRUE(pick.pending().empty());
    EXPECT_EQ(document.undoCount(), 1u);
    // The next pair is named after the free number; undo takes the pair away as one step.
    placePair(50, 10);
    EXPECT_EQ(document.scene().plan.landmarks.back().name, "L2");
    document.undo();
    document.undo();
    EXPECT_TRUE(document.scene().plan.landmarks.empty());
}

TEST_F(PickModeTest, EachSideLooksThroughTheOtherAndMissesSayWhy) {
    pick.start(PickTool::Landmark, implant());
    // The patient's side over the implant: no volume there.
    PickOutcome onMesh = click(implantPoint(20, 40));
    EXPECT_EQ(onMesh.pick.kind, PickedKind::Nothing);
    EXPECT_TRUE(pick.pending().empty());
    EXPECT_NE(pick.message().find("no volume"), std::string::npos) << pick.message();
    ASSERT_FALSE(click(patientPoint(20, 40)).command);
    EXPECT_TRUE(pick.message().empty());
    // The mesh's side over the patient: the implant is not there.
    PickOutcome onVolume = click(patientPoint(30, 30));
    EXPECT_EQ(onVolume.pick.kind, PickedKind::Nothing);
    EXPECT_NE(pick.message().find("'implant' is not under the cursor"), std::string::npos) << pick.message();
    EXPECT_EQ(pick.pending().size(), 1u) << "the patient's point waits for its mesh point";
    // Esc drops the pending point, a second Esc leaves the mode.
    pick.escape();
    EXPECT_TRUE(pick.pending().empty());
    EXPECT_TRUE(pick.active());
    pick.escape();
    EXPECT_FALSE(pick.active());
    EXPECT_TRUE(document.scene().plan.landmarks.empty());
}

TEST_F(PickModeTest, ALandmarkNeedsAMesh) {
    pick.start(PickTool::Landmark, kNoObjectId);
    PickOutcome outcome = click(patientPoint(20, 40));
    EXPECT_FALSE(outcome.command);
    EXPECT_TRUE(pick.pending().empty());
    EXPECT_NE(pick.message().find("select a mesh"), std::string::npos);
}

TEST_F(PickModeTest, DistanceAndAngleArePlacedOnWhateverIsNearestWithTheirValues) {
    pick.start(PickTool::Distance);
    // On the patient and on the implant: 3 mm apart in y, and from z = 64 - s to 64.
    ASSERT_FALSE(click(patientPoint(10, 20)).command);
    click(implantPoint(10, 23));
    ASSERT_TRUE(executed);
    ASSERT_EQ(document.scene().plan.measurements.size(), 1u);
    const Measurement& distance = document.scene().plan.measurements[0];
    EXPECT_EQ(distance.name, "distance 1");
    const double expected = glm::length(implantPoint(10, 23) - patientPoint(10, 20));
    EXPECT_NEAR(measurementValue(distance), expected, kPickTolerance);
    // A right angle on the patient's plane: arms along x and y from the vertex.
    pick.start(PickTool::Angle);
    click(patientPoint(10, 10));
    click(patientPoint(30, 10));
    EXPECT_EQ(pick.pending().size(), 2u);
    EXPECT_TRUE(document.scene().plan.measurements.size() == 1u);
    click(patientPoint(30, 50));
    ASSERT_TRUE(executed);
    const Measurement& angle = document.scene().plan.measurements.at(1);
    EXPECT_EQ(angle.name, "angle 1");
    ASSERT_TRUE(angle.isAngle());
    // The three points share z: exactly 90 degrees but for rounding.
    EXPECT_NEAR(measurementValue(angle), 90.0, 1e-9);
    document.undo();
    EXPECT_EQ(document.scene().plan.measurements.size(), 1u);
}

TEST_F(PickModeTest, ThePanelRefusesFewerThanThreeAndCollinearPairs) {
    pick.start(PickTool::Landmark, implant());
    placePair(10, 10);
    placePair(20, 20);
    LandmarkRegistrationView two = landmarkRegistrationView(document.scene(), implant(), RegistrationKind::Rigid);
    EXPECT_EQ(two.rows.size(), 2u);
    EXPECT_FALSE(two.fit);
    EXPECT_NE(two.refusal.find("at least 3"), std::string::npos) << two.refusal;
    std::string refusal;
    EXPECT_FALSE(registrationCommand(document.scene(), implant(), RegistrationKind::Rigid, refusal));
    EXPECT_EQ(refusal, two.refusal);
    placePair(30, 30);  // on the line of the first two
    LandmarkRegistrationView line = landmarkRegistrationView(document.scene(), implant(), RegistrationKind::Rigid);
    EXPECT_FALSE(line.fit);
    EXPECT_NE(line.refusal.find("nearly collinear"), std::string::npos) << line.refusal;
    // Each row's distance at the current pose: |pose * moving - fixed|.
    for (const LandmarkRow& row : line.rows)
        EXPECT_NEAR(row.distanceNow,
                    glm::length(glm::dvec3(test::implantPose() * glm::dvec4(row.pair.moving, 1.0)) - row.pair.fixed), 1e-9);
}

TEST_F(PickModeTest, RegisterMovesTheMeshToTheFitAsOneUndoStep) {
    pick.start(PickTool::Landmark, implant());
    placePair(10, 10);
    placePair(50, 12);
    placePair(30, 55);
    placePair(12, 40);
    LandmarkRegistrationView view = landmarkRegistrationView(document.scene(), implant(), RegistrationKind::Rigid);
    ASSERT_TRUE(view.fit) << view.refusal;
    ASSERT_EQ(view.rows.size(), 4u);
    // Exact correspondences: the FRE and residuals are rounding only.
    EXPECT_LT(view.fit->result.fre, 1e-9);
    for (const LandmarkRow& row : view.rows) {
        ASSERT_TRUE(row.fitResidual);
        EXPECT_LT(*row.fitResidual, 1e-9);
        EXPECT_GT(row.distanceNow, 50.0) << "the implant is far from the patient before Register";
    }
    // The TRE of exact pairs is 0 too (<FLE^2> from an FRE of 0).
    EXPECT_LT(view.fit->treAtMeshCentre, 1e-8);
    EXPECT_FALSE(view.registered);
    const size_t steps = document.undoCount();
    std::string refusal;
    auto command = registrationCommand(document.scene(), implant(), RegistrationKind::Rigid, refusal);
    ASSERT_TRUE(command) << refusal;
    ASSERT_TRUE(document.execute(std::move(command)));
    EXPECT_EQ(document.undoCount(), steps + 1);
    const glm::dmat4& pose = findMesh(document.scene(), implant())->transform;
    const glm::dmat4 expected = test::registeredPose();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(pose[c][r], expected[c][r], 1e-9) << c << "," << r;
    EXPECT_TRUE(landmarkRegistrationView(document.scene(), implant(), RegistrationKind::Rigid).registered);
    document.undo();
    EXPECT_EQ(findMesh(document.scene(), implant())->transform, test::implantPose());
    EXPECT_EQ(document.scene().plan.landmarks.size(), 4u) << "undoing Register keeps the pairs";
}

// Typed pairs: one at the mesh's centre to start from, then its points typed
// (moves). Pairs of the implant scaled by 2 about its centre: the similarity
// fit recovers the scale, the rigid one cannot (FRE > 0).
TEST_F(PickModeTest, TypedPairsAndASimilarityFitRecoverAScale) {
    const size_t before = document.undoCount();
    ASSERT_TRUE(document.execute(typedLandmarkCommand(document.scene(), implant())));
    EXPECT_EQ(document.undoCount(), before + 1);
    const LandmarkPair first = document.scene().plan.landmarks.at(0);
    EXPECT_EQ(first.name, "L1");
    EXPECT_EQ(first.moving, glm::dvec3(0.0)) << "the box's centre in its own frame";
    EXPECT_NEAR(glm::length(first.fixed - glm::dvec3(132, 32, 32)), 0.0, 1e-12) << "where the pose puts it";
    const glm::dvec3 corners[] = {{10, 0, 0}, {0, 20, 0}, {0, 0, 30}, {-10, -5, 7}};
    for (size_t i = 0; i < 4; ++i) {
        ASSERT_TRUE(document.execute(typedLandmarkCommand(document.scene(), implant())));
        LandmarkPair typed = document.scene().plan.landmarks.back();
        typed.moving = corners[i];
        typed.fixed = glm::dvec3(5, 6, 7) + 2.0 * corners[i];
        ASSERT_TRUE(document.execute(std::make_unique<EditLandmark>(PlanEdit::Move, typed)));
    }
    document.execute(std::make_unique<EditLandmark>(PlanEdit::Remove, first));
    LandmarkRegistrationView rigid = landmarkRegistrationView(document.scene(), implant(), RegistrationKind::Rigid);
    ASSERT_TRUE(rigid.fit) << rigid.refusal;
    EXPECT_GT(rigid.fit->result.fre, 1.0);
    LandmarkRegistrationView similar = landmarkRegistrationView(document.scene(), implant(), RegistrationKind::Similarity);
    ASSERT_TRUE(similar.fit) << similar.refusal;
    EXPECT_NEAR(similar.fit->result.scale, 2.0, 1e-12);
    EXPECT_LT(similar.fit->result.fre, 1e-9);
    std::string refusal;
    ASSERT_TRUE(document.execute(registrationCommand(document.scene(), implant(), RegistrationKind::Similarity, refusal)));
    const glm::dmat4& pose = findMesh(document.scene(), implant())->transform;
    for (size_t i = 0; i < 4; ++i)
        EXPECT_NEAR(glm::length(glm::dvec3(pose * glm::dvec4(corners[i], 1.0)) - (glm::dvec3(5, 6, 7) + 2.0 * corners[i])),
                    0.0, 1e-9);
}

TEST_F(PickModeTest, TheStateGivesEachPointWhereItIsDrawn) {
    pick.start(PickTool::Landmark, implant());
    placePair(20, 40);
    click(patientPoint(44, 12));
    const double left = 340.0;
    nlohmann::json state = planningStateJson(document.scene(), view(), left, pick);
    EXPECT_EQ(state["pick"]["tool"], "landmark");
    ASSERT_EQ(state["pick"]["pending"].size(), 1u);
    ASSERT_EQ(state["landmarks"].size(), 1u);
    const nlohmann::json& pair = state["landmarks"][0];
    EXPECT_EQ(pair["mesh"], "implant");
    const glm::dvec2 fixedPixel = pixelOf(patientPoint(20, 40)), movingPixel = pixelOf(implantPoint(20, 40));
    EXPECT_NEAR(pair["fixed_pixel"][0].get<double>(), fixedPixel.x + left, 1e-6);
    EXPECT_NEAR(pair["fixed_pixel"][1].get<double>(), fixedPixel.y, 1e-6);
    EXPECT_NEAR(pair["moving_pixel"][0].get<double>(), movingPixel.x + left, 1e-6);
    EXPECT_NEAR(pair["moving_pixel"][1].get<double>(), movingPixel.y, 1e-6);
}

TEST(ClickOrDrag, APressIsAClickUnlessTheCursorLeavesTheSlop) {
    ClickOrDrag press;
    press.press({100, 100});
    EXPECT_FALSE(press.becameDrag({103, 102}));  // 3.6 px: within 4
    EXPECT_TRUE(press.release());
    EXPECT_FALSE(press.held());
    press.press({100, 100});
    EXPECT_TRUE(press.becameDrag({100, 104.5}));
    EXPECT_FALSE(press.becameDrag({100, 120})) << "once";
    EXPECT_FALSE(press.release()) << "a drag is not a click";
}

TEST(FirstFreeName, TakesTheLowestFreeNumber) {
    EXPECT_EQ(firstFreeName("L", {}), "L1");
    EXPECT_EQ(firstFreeName("L", {"L1", "L3"}), "L2");
    EXPECT_EQ(firstFreeName("angle ", {"angle 1", "angle 2"}), "angle 3");
}

// A mis-clicked side mended by picking it again: one click, one undo step
// that moves that side alone; the fit's FRE and residuals follow (exact
// pairs again: rounding only). The patient's side is picked on the volume,
// the mesh's on the pair's mesh, in its own frame; Esc keeps the point.
TEST_F(PickModeTest, OneSideOfAPairPickedAgainIsOneMoveAndTheFitFollows) {
    pick.start(PickTool::Landmark, implant());
    placePair(10, 10);
    placePair(50, 12);
    placePair(30, 55);
    // The fourth pair mis-clicked on the patient: (16, 40) for (12, 40).
    ASSERT_FALSE(click(patientPoint(16, 40)).command);
    click(implantPoint(12, 40));
    ASSERT_TRUE(executed);
    auto fre = [&] {
        LandmarkRegistrationView view = landmarkRegistrationView(document.scene(), implant(), RegistrationKind::Rigid);
        EXPECT_TRUE(view.fit) << view.refusal;
        return view.fit ? view.fit->result.fre : -1.0;
    };
    const double misclicked = fre();
    EXPECT_GT(misclicked, 0.1) << "4 mm off on one of four pairs cannot be fitted away";
    const LandmarkPair before = document.scene().plan.landmarks.at(3);
    const size_t steps = document.undoCount();

    pick.startReplacing(before, LandmarkSide::Patient);
    ASSERT_TRUE(pick.replacing());
    EXPECT_EQ(pick.tool(), PickTool::Landmark);
    EXPECT_TRUE(pick.options().volumes);
    EXPECT_FALSE(pick.options().meshes) << "the patient's side looks through the implant";
    EXPECT_NE(pick.prompt(document.scene()).find("'L4'"), std::string::npos) << pick.prompt(document.scene());
    // A miss says why and keeps waiting.
    click(glm::dvec3(-10, 32, 64));  // left of the patient, in the image
    EXPECT_FALSE(executed);
    EXPECT_TRUE(pick.replacing());
    EXPECT_FALSE(pick.message().empty());
    // The click: the patient's point moves, the mesh's stays, one step.
    click(patientPoint(12, 40));
    ASSERT_TRUE(executed) << pick.message();
    EXPECT_FALSE(pick.replacing());
    EXPECT_EQ(pick.tool(), PickTool::Landmark) << "back to the tool it was in";
    EXPECT_TRUE(pick.pending().empty());
    EXPECT_EQ(document.undoCount(), steps + 1);
    const LandmarkPair& mended = document.scene().plan.landmarks.at(3);
    EXPECT_EQ(mended.name, "L4");
    EXPECT_EQ(document.scene().plan.landmarks.size(), 4u);
    EXPECT_NEAR(glm::length(mended.fixed - patientPoint(12, 40)), 0.0, kPickTolerance);
    EXPECT_EQ(mended.moving, before.moving);
    EXPECT_LT(fre(), 1e-9);
    // Undo: the mis-click back, and its FRE.
    document.undo();
    EXPECT_EQ(document.scene().plan.landmarks.at(3), before);
    EXPECT_EQ(fre(), misclicked);
    document.redo();

    // The mesh's side, from the mode off: picked on the implant only, in its
    // own frame; the mode off again after.
    pick.stop();
    LandmarkPair moved = document.scene().plan.landmarks.at(1);
    moved.moving = implantLocal(46, 12);
    ASSERT_TRUE(document.execute(std::make_unique<EditLandmark>(PlanEdit::Move, moved)));
    EXPECT_GT(fre(), 0.1);
    pick.startReplacing(moved, LandmarkSide::Mesh);
    EXPECT_TRUE(pick.options().meshes);
    EXPECT_FALSE(pick.options().volumes);
    EXPECT_EQ(pick.options().onlyMesh, implant());
    // Esc keeps the point and leaves re-placing.
    pick.escape();
    EXPECT_FALSE(pick.replacing());
    EXPECT_EQ(pick.tool(), PickTool::Off);
    pick.startReplacing(moved, LandmarkSide::Mesh);
    click(implantPoint(50, 12));
    ASSERT_TRUE(executed) << pick.message();
    EXPECT_NEAR(glm::length(document.scene().plan.landmarks.at(1).moving - implantLocal(50, 12)), 0.0, kPickTolerance);
    EXPECT_EQ(document.scene().plan.landmarks.at(1).fixed, moved.fixed);
    EXPECT_LT(fre(), 1e-9);
    EXPECT_EQ(pick.tool(), PickTool::Off);

    // A pair gone before the click (undone): nothing placed, said why.
    pick.startReplacing(document.scene().plan.landmarks.at(3), LandmarkSide::Patient);
    while (document.scene().plan.landmarks.size() > 3) document.undo();
    click(patientPoint(12, 40));
    EXPECT_FALSE(executed);
    EXPECT_NE(pick.message().find("gone"), std::string::npos) << pick.message();
    EXPECT_FALSE(pick.replacing());
}

}  // namespace
}  // namespace dovetail
