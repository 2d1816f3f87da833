// Issue 13's UI session, driven by real X input under Xvfb: open the analytic
// scene of landmark_scene.h, L for landmark picking, click four pairs (each
// the patient's point on the volume, then the same point on the implant),
// press Register: the implant moves to the pose the fit predicts (closed
// form: unturned at (32, 32, 32 - s)); undo puts it back, redo registers it
// again; a distance placed with D; Ctrl+S: the saved plan holds the pairs,
// the measurement and the registered pose. Esc drops a half-placed pair; a
// drag in pick mode orbits and places nothing.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "io/scene_file.h"
#include "scene/view_ray.h"
#include "tests/ui/landmark_scene.h"
#include "tests/ui/window_driver.h"

namespace dovetail {
namespace {

using test::ViewerProcess;
using test::VirtualDisplay;

// Clicks land on whole window pixels and the scene puts every landmark on a
// whole pixel (0.5 mm a pixel, points on the half-millimetre grid), so the
// picks are exact but for rounding (pick_mode_test.cpp: 1e-9 mm).
constexpr double kExact = 1e-6;

glm::dmat4 transformOf(const nlohmann::json& state) {
    const nlohmann::json& m = state.at("transform");  // row-major
    glm::dmat4 transform(1.0);
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column) transform[column][row] = m[4 * row + column].get<double>();
    return transform;
}

double largestDifference(const glm::dmat4& a, const glm::dmat4& b) {
    double largest = 0.0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) largest = std::max(largest, std::abs(a[c][r] - b[c][r]));
    return largest;
}

glm::dvec3 vectorOf(const nlohmann::json& v) { return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}; }

class LandmarkWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(display.ok()) << "no Xvfb";
        folder = test::makeTemporaryFolder("dovetail-landmarks");
        ASSERT_FALSE(folder.empty());
        scenePath = folder + "/plan.json";
        std::ofstream(scenePath) << test::kLandmarkScene;
        camera = parseSceneText(test::kLandmarkScene, "landmark scene", folder).camera;
    }
    void TearDown() override { std::filesystem::remove_all(folder); }

    // The window pixel where `world` is seen (the image starts `left` pixels in).
    glm::dvec2 windowPixel(const glm::dvec3& world, double left) const {
        return projectToPixel(camera, test::kLandmarkView, test::kLandmarkView, world).pixel + glm::dvec2(left, 0.0);
    }
    void click(ViewerProcess& viewer, const glm::dvec2& at) const {
        viewer.moveTo(at.x, at.y);
        std::this_thread::sleep_for(std::chrono::milliseconds(150));
        viewer.xdotool("click 1");
        std::this_thread::sleep_for(std::chrono::milliseconds(150));
    }
    // Scrolls the panel (the wheel over it) until the Register button is inside the window.
    nlohmann::json registerButtonShown(ViewerProcess& viewer, nlohmann::json state) {
        auto shown = [](const nlohmann::json& s) {
            const nlohmann::json& panel = s["planning"]["landmark_panel"];
            if (!panel.value("shown", false)) return false;
            const nlohmann::json& box = panel["register_button"];
            return box[1].get<double>() >= 0.0 && box[3].get<double>() <= s["window"][1].get<double>() - 2.0;
        };
        for (int i = 0; i < 30 && !shown(state); ++i) {
            viewer.moveTo(100, 200);
            viewer.xdotool("click 5");
            state = viewer.state();
        }
        EXPECT_TRUE(shown(state)) << state["planning"].dump();
        return state;
    }

    // Scrolls the panel until the pick-again button of `pair`'s `side` is inside the window.
    nlohmann::json pickAgainShown(ViewerProcess& viewer, nlohmann::json state, const std::string& pair,
                                  const std::string& side) {
        auto box = [&](const nlohmann::json& s) -> const nlohmann::json* {
            const nlohmann::json& buttons = s["planning"]["landmark_panel"]["pick_again_buttons"];
            if (!buttons.contains(pair) || !buttons[pair].contains(side)) return nullptr;
            return &buttons[pair][side];
        };
        auto shown = [&](const nlohmann::json& s) {
            const nlohmann::json* b = box(s);
            return b && (*b)[1].get<double>() >= 0.0 && (*b)[3].get<double>() <= s["window"][1].get<double>() - 2.0;
        };
        for (int i = 0; i < 30 && !shown(state); ++i) {
            viewer.moveTo(100, 200);
            viewer.xdotool("click 5");
            state = viewer.state();
        }
        EXPECT_TRUE(shown(state)) << state["planning"].dump();
        return state;
    }
    glm::dvec2 pickAgainButton(const nlohmann::json& state, const std::string& pair, const std::string& side) const {
        const nlohmann::json& b = state["planning"]["landmark_panel"]["pick_again_buttons"][pair][side];
        return {std::round(0.5 * (b[0].get<double>() + b[2].get<double>())),
                std::round(0.5 * (b[1].get<double>() + b[3].get<double>()))};
    }

    VirtualDisplay display;
    std::string folder, scenePath;
    Camera camera;
};

TEST_F(LandmarkWindowTest, PairsClickedRegisteredUndoneRedoneAndSavedWithTheMeasurement) {
    const std::string shot = folder + "/landmarks.png";
    ViewerProcess viewer(scenePath, folder + "/state.json", shot);
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    nlohmann::json opened = viewer.state();
    ASSERT_FALSE(opened.empty()) << viewer.log();
    ASSERT_TRUE(opened["loaded"]) << opened.dump(2);
    ASSERT_EQ(opened["image"]["width"], test::kLandmarkView);
    ASSERT_EQ(opened["image"]["height"], test::kLandmarkView);
    ASSERT_EQ(opened["selected_mesh"], "implant");
    const double left = opened["image"]["x"].get<double>();
    EXPECT_LT(largestDifference(transformOf(opened), test::implantPose()), 1e-12);

    // Pick mode: L.
    viewer.moveTo(left + 200, 390);  // over the image, off everything drawn
    viewer.key("l");
    nlohmann::json picking = viewer.state();
    EXPECT_EQ(picking["planning"]["pick"]["tool"], "landmark") << picking["planning"].dump();

    // A half pair dropped by Esc; a second Esc leaves the mode, L enters it again.
    click(viewer, windowPixel(test::patientPoint(40, 40), left));
    nlohmann::json half = viewer.state();
    ASSERT_EQ(half["planning"]["pick"]["pending"].size(), 1u) << half["planning"].dump();
    viewer.key("Escape");
    nlohmann::json dropped = viewer.state();
    EXPECT_TRUE(dropped["planning"]["pick"]["pending"].empty());
    EXPECT_EQ(dropped["planning"]["pick"]["tool"], "landmark");
    viewer.key("Escape");
    EXPECT_EQ(viewer.state()["planning"]["pick"]["tool"], "off");
    viewer.key("l");

    // Four pairs: the patient's point, then the implant's.
    const glm::dvec2 pairs[] = {{10, 10}, {50, 12}, {30, 55}, {12, 40}};
    for (size_t i = 0; i < 4; ++i) {
        click(viewer, windowPixel(test::patientPoint(pairs[i].x, pairs[i].y), left));
        click(viewer, windowPixel(test::implantPoint(pairs[i].x, pairs[i].y), left));
        if (i == 1) {  // two pairs: the panel refuses to fit, and says why
            nlohmann::json two = viewer.state();
            const std::string refusal = two["planning"]["landmark_panel"]["refusal"];
            EXPECT_NE(refusal.find("at least 3"), std::string::npos) << refusal;
        }
    }
    nlohmann::json placed = viewer.state();
    ASSERT_FALSE(placed.empty()) << viewer.log();
    const nlohmann::json& landmarks = placed["planning"]["landmarks"];
    ASSERT_EQ(landmarks.size(), 4u) << placed["planning"].dump(2);
    EXPECT_EQ(placed["undo_count"], 4) << "each pair is one undo step";
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(landmarks[i]["name"], "L" + std::to_string(i + 1));
        EXPECT_EQ(landmarks[i]["mesh"], "implant");
        EXPECT_LT(glm::length(vectorOf(landmarks[i]["fixed"]) - test::patientPoint(pairs[i].x, pairs[i].y)), kExact);
        EXPECT_LT(glm::length(vectorOf(landmarks[i]["moving"]) - test::implantLocal(pairs[i].x, pairs[i].y)), kExact);
    }
    const nlohmann::json& panel = placed["planning"]["landmark_panel"];
    EXPECT_EQ(panel["refusal"], "");
    EXPECT_LT(panel["fre"].get<double>(), kExact);
    EXPECT_FALSE(panel["registered"]);

    // Register, found in the panel and pressed.
    nlohmann::json ready = registerButtonShown(viewer, placed);
    const nlohmann::json& button = ready["planning"]["landmark_panel"]["register_button"];
    click(viewer, {0.5 * (button[0].get<double>() + button[2].get<double>()),
                   0.5 * (button[1].get<double>() + button[3].get<double>())});
    nlohmann::json registered = viewer.state();
    EXPECT_LT(largestDifference(transformOf(registered), test::registeredPose()), kExact)
        << registered["transform"].dump();
    EXPECT_EQ(registered["undo_count"], 5) << "Register is one undo step";
    EXPECT_TRUE(registered["planning"]["landmark_panel"]["registered"]);
    // Each pair drawn where its two points now meet.
    for (const nlohmann::json& pair : registered["planning"]["landmarks"])
        EXPECT_LT(std::hypot(pair["fixed_pixel"][0].get<double>() - pair["moving_pixel"][0].get<double>(),
                             pair["fixed_pixel"][1].get<double>() - pair["moving_pixel"][1].get<double>()),
                  1e-6);

    // Undo: the implant back where it was, the pairs kept; redo: registered again.
    viewer.moveTo(left + 200, 390);
    viewer.key("ctrl+z");
    nlohmann::json undone = viewer.state();
    EXPECT_LT(largestDifference(transformOf(undone), test::implantPose()), 1e-12);
    EXPECT_EQ(undone["planning"]["landmarks"].size(), 4u);
    viewer.key("ctrl+shift+z");
    nlohmann::json redone = viewer.state();
    EXPECT_LT(largestDifference(transformOf(redone), test::registeredPose()), kExact);

    // A distance: D, then two clicks on the patient 20 mm apart (its top face, z = 64 - s).
    viewer.key("d");
    EXPECT_EQ(viewer.state()["planning"]["pick"]["tool"], "distance");
    click(viewer, windowPixel(test::patientPoint(8, 60), left));
    click(viewer, windowPixel(test::patientPoint(28, 60), left));
    viewer.moveTo(left + 200, 390);
    nlohmann::json measured = viewer.state();
    ASSERT_EQ(measured["planning"]["measurements"].size(), 1u) << measured["planning"].dump();
    EXPECT_NEAR(measured["planning"]["measurements"][0]["value"].get<double>(), 20.0, kExact);
    EXPECT_EQ(measured["planning"]["measurements"][0]["unit"], "mm");

    // Save: the plan file holds the pairs, the measurement and the registered pose.
    viewer.key("ctrl+s");
    nlohmann::json saved = viewer.state();
    EXPECT_FALSE(saved["modified"]) << saved["errors"].dump();
    // A drag in pick mode orbits the camera and places nothing (a camera move is no edit of the plan).
    viewer.key("l");
    const glm::dvec2 from = windowPixel(test::patientPoint(30, 30), left);
    viewer.drag(from.x, from.y, from.x + 30, from.y);
    nlohmann::json orbited = viewer.state();
    EXPECT_NE(orbited["camera"], saved["camera"]) << "the drag did not orbit";
    EXPECT_TRUE(orbited["planning"]["pick"]["pending"].empty()) << "a drag placed a point";
    EXPECT_EQ(orbited["planning"]["landmarks"].size(), 4u);
    EXPECT_EQ(orbited["undo_count"], saved["undo_count"]);
    viewer.key("ctrl+q");
    EXPECT_EQ(viewer.waitForExit(), 0) << viewer.log();
    const Scene plan = loadSceneFile(scenePath);
    ASSERT_EQ(plan.plan.landmarks.size(), 4u);
    ASSERT_EQ(plan.meshes.size(), 1u);
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(plan.plan.landmarks[i].mesh, plan.meshes[0].id);
        EXPECT_LT(glm::length(plan.plan.landmarks[i].fixed - test::patientPoint(pairs[i].x, pairs[i].y)), kExact);
        EXPECT_LT(glm::length(plan.plan.landmarks[i].moving - test::implantLocal(pairs[i].x, pairs[i].y)), kExact);
    }
    EXPECT_LT(largestDifference(plan.meshes[0].transform, test::registeredPose()), kExact);
    ASSERT_EQ(plan.plan.measurements.size(), 1u);
    EXPECT_EQ(plan.plan.measurements[0].points.size(), 2u);
}

// A mis-clicked side mended by picking it again (issue 13's leftover): two
// pairs of four mis-clicked, one on the patient (4 mm off), one on the
// implant; each pair's "pick" button beside the side, then one click in the
// view: the side moves alone, one undo step each, and the panel's FRE
// follows to that of exact pairs (rounding); undo brings the mis-click and
// its FRE back; the saved plan holds the mended points.
TEST_F(LandmarkWindowTest, AMisclickedSideIsPickedAgainAndTheFitFollows) {
    const std::string shot = folder + "/pick_again.png";
    ViewerProcess viewer(scenePath, folder + "/state.json", shot);
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    nlohmann::json opened = viewer.state();
    ASSERT_TRUE(opened["loaded"]) << opened.dump(2);
    const double left = opened["image"]["x"].get<double>();
    viewer.moveTo(left + 200, 390);
    viewer.key("l");
    const glm::dvec2 pairs[] = {{10, 10}, {50, 12}, {30, 55}, {12, 40}};
    for (size_t i = 0; i < 4; ++i) {
        const glm::dvec2 patient = i == 3 ? glm::dvec2(16, 40) : pairs[i];  // L4 mis-clicked on the patient
        const glm::dvec2 implant = i == 1 ? glm::dvec2(46, 12) : pairs[i];  // L2 on the implant
        click(viewer, windowPixel(test::patientPoint(patient.x, patient.y), left));
        click(viewer, windowPixel(test::implantPoint(implant.x, implant.y), left));
    }
    nlohmann::json placed = viewer.state();
    ASSERT_EQ(placed["planning"]["landmarks"].size(), 4u) << placed["planning"].dump(2);
    const double misclicked = placed["planning"]["landmark_panel"]["fre"].get<double>();
    EXPECT_GT(misclicked, 0.1) << "two pairs 4 mm off cannot be fitted away";
    const int steps = placed["undo_count"].get<int>();

    // The patient's side of L4: its button, then the point in the view.
    nlohmann::json ready = pickAgainShown(viewer, placed, "L4", "patient");
    click(viewer, pickAgainButton(ready, "L4", "patient"));
    nlohmann::json waiting = viewer.state();
    ASSERT_TRUE(waiting["planning"]["pick"].contains("replacing")) << waiting["planning"]["pick"].dump() << ready["planning"]["landmark_panel"].dump();
    EXPECT_EQ(waiting["planning"]["pick"]["replacing"]["landmark"], "L4");
    EXPECT_EQ(waiting["planning"]["pick"]["replacing"]["side"], "patient");
    EXPECT_NE(waiting["planning"]["pick"]["prompt"].get<std::string>().find("'L4'"), std::string::npos);
    click(viewer, windowPixel(test::patientPoint(12, 40), left));
    nlohmann::json mended = viewer.state();
    const nlohmann::json& l4 = mended["planning"]["landmarks"][3];
    EXPECT_LT(glm::length(vectorOf(l4["fixed"]) - test::patientPoint(12, 40)), kExact);
    EXPECT_LT(glm::length(vectorOf(l4["moving"]) - test::implantLocal(12, 40)), kExact) << "the other side stays";
    EXPECT_EQ(mended["undo_count"], steps + 1) << "one undo step";
    EXPECT_FALSE(mended["planning"]["pick"].contains("replacing"));
    EXPECT_EQ(mended["planning"]["pick"]["tool"], "landmark") << "back to placing pairs";
    EXPECT_EQ(mended["planning"]["landmarks"].size(), 4u);
    const double oneLeft = mended["planning"]["landmark_panel"]["fre"].get<double>();
    EXPECT_LT(oneLeft, misclicked);
    EXPECT_GT(oneLeft, 0.1) << "L2 is still off";

    // The implant's side of L2, picked on the implant in its own frame.
    ready = pickAgainShown(viewer, mended, "L2", "mesh");
    click(viewer, pickAgainButton(ready, "L2", "mesh"));
    EXPECT_EQ(viewer.state()["planning"]["pick"]["replacing"]["side"], "mesh");
    click(viewer, windowPixel(test::implantPoint(50, 12), left));
    nlohmann::json both = viewer.state();
    const nlohmann::json& l2 = both["planning"]["landmarks"][1];
    EXPECT_LT(glm::length(vectorOf(l2["moving"]) - test::implantLocal(50, 12)), kExact);
    EXPECT_LT(glm::length(vectorOf(l2["fixed"]) - test::patientPoint(50, 12)), kExact);
    EXPECT_EQ(both["undo_count"], steps + 2);
    // Exact pairs again: the FRE and the residuals are rounding only.
    EXPECT_LT(both["planning"]["landmark_panel"]["fre"].get<double>(), kExact);
    for (const nlohmann::json& residual : both["planning"]["landmark_panel"]["residuals"])
        EXPECT_LT(residual.get<double>(), kExact);

    // Undo: L2's mis-click and the FRE with it; redo mends it again.
    viewer.moveTo(left + 200, 390);
    viewer.key("ctrl+z");
    nlohmann::json undone = viewer.state();
    EXPECT_LT(glm::length(vectorOf(undone["planning"]["landmarks"][1]["moving"]) - test::implantLocal(46, 12)), kExact);
    EXPECT_NEAR(undone["planning"]["landmark_panel"]["fre"].get<double>(), oneLeft, 1e-9);
    viewer.key("ctrl+shift+z");
    EXPECT_LT(viewer.state()["planning"]["landmark_panel"]["fre"].get<double>(), kExact);

    viewer.key("ctrl+s");
    EXPECT_FALSE(viewer.state()["modified"]);
    viewer.key("ctrl+q");
    EXPECT_EQ(viewer.waitForExit(), 0) << viewer.log();
    const Scene plan = loadSceneFile(scenePath);
    ASSERT_EQ(plan.plan.landmarks.size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_LT(glm::length(plan.plan.landmarks[i].fixed - test::patientPoint(pairs[i].x, pairs[i].y)), kExact);
        EXPECT_LT(glm::length(plan.plan.landmarks[i].moving - test::implantLocal(pairs[i].x, pairs[i].y)), kExact);
    }
}

}  // namespace
}  // namespace dovetail
