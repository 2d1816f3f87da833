// The scalpel-path panel in the workstation's window, driven by real X input
// on the scalpel rehearsal scene with a path added: the depth slider dragged
// with the mouse advances the blade along the path by the depth the pointer
// asks for, one undo step that ctrl+z takes back; the profile, computed off
// the UI thread, gives the first depth under the margin that
// `dovetail plan-check` gives; F6 shows the view perpendicular to the path.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <glm/glm.hpp>

#include "io/scene_file.h"
#include "tests/app/run_dovetail.h"
#include "tests/ui/window_driver.h"

namespace dovetail {
namespace {

namespace fs = std::filesystem;
using test::ViewerProcess;
using test::VirtualDisplay;

const fs::path kScenes = fs::path(DOVETAIL_SOURCE) / "sample_data/scenes";
const glm::dvec3 kEntry(30, -30, 50), kTarget(48, 2, -3);  // from the blade, 65 mm into a vessel near the middle

glm::dvec3 vec3(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }
// The translation of a row-major 4x4 (the state's "transform"): the blade's tip.
glm::dvec3 tipOf(const nlohmann::json& transform) {
    return {transform[3].get<double>(), transform[7].get<double>(), transform[11].get<double>()};
}

// scalpel_rehearsal.json with its files found from anywhere, a path for its
// scalpel into the vessels, and a window tall enough for the panel (a
// cheaper render: the test is of the panel, not the picture).
std::string writeScene(const std::string& folder) {
    nlohmann::json scene = nlohmann::json::parse(std::ifstream(kScenes / "scalpel_rehearsal.json"));
    for (const char* list : {"volumes", "meshes"})
        for (nlohmann::json& object : scene[list])
            object["file"] = fs::weakly_canonical(kScenes / object["file"].get<std::string>()).string();
    scene["scalpel_paths"] = {{{"mesh", "scalpel"}, {"entry", {kEntry.x, kEntry.y, kEntry.z}},
                               {"target", {kTarget.x, kTarget.y, kTarget.z}}, {"depth", 0}, {"margin", 2},
                               {"volume", scene["volumes"][1]["name"]}, {"threshold", 120}, {"profile_samples", 64}}};
    scene["render"] = {{"width", 480}, {"height", 980}, {"slices", 48}, {"msaa", 1}};
    const std::string path = folder + "/rehearsal.json";
    std::ofstream(path) << scene.dump(2);
    return path;
}

class ScalpelPathWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        if (!fs::exists(kScenes / "../generated/ch2.nii.gz")) GTEST_SKIP() << "sample_data/generated is missing";
        ASSERT_TRUE(display.ok()) << "no Xvfb";
        folder = test::makeTemporaryFolder("dovetail-path");
        ASSERT_FALSE(folder.empty());
    }
    void TearDown() override {
        if (!folder.empty()) fs::remove_all(folder);
    }
    VirtualDisplay display;
    std::string folder;
};

TEST_F(ScalpelPathWindowTest, DepthSliderAdvancesTheBladeAndTheProfileMatchesPlanCheck) {
    const std::string scene = writeScene(folder), shot = folder + "/shot.png";
    ViewerProcess viewer(scene, folder + "/state.json", shot);
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    // The profile comes in off the UI thread; the state is asked again until it has.
    nlohmann::json state;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(3);
    while (std::chrono::steady_clock::now() < deadline) {
        state = viewer.state();
        ASSERT_FALSE(state.empty()) << viewer.log();
        if (state["scalpel_path"].contains("first_depth_under_margin")) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    const nlohmann::json& path = state["scalpel_path"];
    ASSERT_TRUE(path.contains("first_depth_under_margin")) << state.dump(2);
    ASSERT_TRUE(path.contains("slider")) << "the path panel is not on screen: " << state.dump(2);
    EXPECT_EQ(path["mesh"], "scalpel");
    const double length = path["length"].get<double>();
    EXPECT_NEAR(length, glm::length(kTarget - kEntry), 1e-12);

    // The same figure as the command line's, from the same plan.
    test::CommandResult check = test::runDovetail("plan-check " + scene + " --json");
    ASSERT_EQ(check.code, 0) << check.output;
    const nlohmann::json report = nlohmann::json::parse(check.output.substr(check.output.find('{')));
    ASSERT_EQ(report["scalpel_paths"].size(), 1u);
    const nlohmann::json& expected = report["scalpel_paths"][0]["first_depth_under_margin_mm"];
    ASSERT_TRUE(expected.is_number()) << "the path never comes under the margin: " << check.output;
    // Both run clearanceProfile on the same scene: the same number (to the
    // JSON's 17 significant digits, shortest round trip).
    EXPECT_EQ(path["first_depth_under_margin"].get<double>(), expected.get<double>());
    EXPECT_EQ(path["profile_samples"], 64);

    // The drag: pressed at 20% of the slider's track, released at 70%. A
    // press puts the depth where the pointer is; the pointer is a whole pixel.
    const glm::dvec2 zero(path["slider"]["zero"][0].get<double>(), path["slider"]["zero"][1].get<double>());
    const glm::dvec2 full(path["slider"]["full"][0].get<double>(), path["slider"]["full"][1].get<double>());
    ASSERT_GT(full.x - zero.x, 100.0);
    const double fromX = std::round(zero.x + 0.2 * (full.x - zero.x));
    const double toX = std::round(zero.x + 0.7 * (full.x - zero.x));
    const glm::dvec3 tipBefore = tipOf(state["transform"]);
    EXPECT_NEAR(glm::length(tipBefore - kEntry), 0.0, 1e-9) << "the blade starts at the entry (depth 0)";
    const int undoBefore = state["undo_count"].get<int>();
    viewer.drag(fromX, zero.y, toX, zero.y);
    nlohmann::json dragged = viewer.state();
    ASSERT_FALSE(dragged.empty()) << viewer.log();
    const double depth = dragged["scalpel_path"]["depth"].get<double>();
    const double millimetresPerPixel = length / (full.x - zero.x);
    // ImGui maps the pointer to (x - zero) / (full - zero) of the length in
    // float: a hundredth of a pixel covers its rounding.
    EXPECT_NEAR(depth, length * (toX - zero.x) / (full.x - zero.x), 0.01 * millimetresPerPixel);
    ASSERT_GT(depth, 0.5 * length);
    // The blade's tip moved that far along the path, and its pose is the path's.
    const glm::dvec3 along = glm::normalize(kTarget - kEntry);
    const glm::dvec3 tipAfter = tipOf(dragged["transform"]);
    EXPECT_NEAR(glm::length(tipAfter - (kEntry + depth * along)), 0.0, 1e-6);  // the state's 6 decimals
    EXPECT_NEAR(glm::length(tipAfter - tipBefore), depth, 1e-6);
    EXPECT_EQ(dragged["undo_count"].get<int>(), undoBefore + 1) << "a drag is one undo step";

    viewer.key("ctrl+z");
    nlohmann::json undone = viewer.state();
    ASSERT_FALSE(undone.empty()) << viewer.log();
    EXPECT_EQ(undone["scalpel_path"]["depth"].get<double>(), 0.0);
    EXPECT_EQ(undone["transform"], state["transform"]);
    EXPECT_EQ(undone["undo_count"].get<int>(), undoBefore);

    // Redo it and open the slice views: a fourth view, perpendicular to the
    // path through the tip, below the three.
    viewer.key("ctrl+shift+z");
    viewer.key("F6");
    nlohmann::json sliced = viewer.state();
    ASSERT_FALSE(sliced.empty()) << viewer.log();
    EXPECT_NEAR(sliced["scalpel_path"]["depth"].get<double>(), depth, 1e-12);
    ASSERT_TRUE(sliced["slices"]["views"].contains("along_path")) << sliced.dump(2);
    const nlohmann::json& alongView = sliced["slices"]["views"]["along_path"];
    EXPECT_GT(alongView["rect"][1].get<double>(), sliced["slices"]["views"]["sagittal"]["rect"][1].get<double>());

    // "look along path": the 3D camera on the line, looking at the target.
    const nlohmann::json& button = sliced["scalpel_path"]["look_along_button"];
    viewer.moveTo(std::round(button[0].get<double>()), std::round(button[1].get<double>()));
    // ImGui must see the pointer over the button in a frame before the press,
    // and the press in a frame before the release: a state read between each
    // waits for those frames (a fixed pause was too short under load).
    ASSERT_FALSE(viewer.state().empty()) << viewer.log();
    viewer.xdotool("mousedown 1");
    ASSERT_FALSE(viewer.state().empty()) << viewer.log();
    viewer.xdotool("mouseup 1");
    nlohmann::json looking = viewer.state();
    ASSERT_FALSE(looking.empty()) << viewer.log();
    const glm::dvec3 eye = vec3(looking["camera"]["eye"]), centre = vec3(looking["camera"]["center"]);
    EXPECT_NEAR(glm::length(centre - kTarget), 0.0, 1e-9);
    EXPECT_NEAR(glm::length(glm::normalize(centre - eye) - along), 0.0, 1e-9);
    EXPECT_NEAR(glm::dot(vec3(looking["camera"]["up"]), along), 0.0, 1e-9);
}

// A light scene for the blade combo: a path for "scalpel" measured to
// "plate", and a "knife" that may take it (the plate may not: it is the
// structure).
const char* const kBladeScene = R"({
  "volumes": [{"name": "patient", "procedural": {"kind": "box", "dims": [8, 8, 8], "spacing": [4, 4, 4], "value": 1},
               "transfer_function": {"points": [[0, 0.8, 0.75, 0.6, 0.05], [1, 0.8, 0.75, 0.6, 0.05]]}}],
  "meshes": [{"name": "scalpel", "procedural": {"kind": "box", "size": [20, 2, 2]}, "color": [0.9, 0.9, 0.9, 1]},
             {"name": "knife", "procedural": {"kind": "box", "size": [24, 4, 4]}, "color": [1, 0.3, 0.2, 1],
              "transform": {"translate": [60, 0, 10]}},
             {"name": "plate", "procedural": {"kind": "box", "size": [10, 10, 2]}, "color": [0.3, 0.6, 1, 0.6],
              "transform": {"translate": [16, 16, 0]}}],
  "scalpel_paths": [{"mesh": "scalpel", "entry": [16, 16, 60], "target": [16, 16, 4], "depth": 10, "margin": 2,
                     "to_mesh": "plate", "profile_samples": 8}],
  "camera": {"eye": [110, -90, 90], "center": [16, 16, 30], "up": [0, 0, 1], "fov_deg": 40},
  "render": {"width": 480, "height": 980, "slices": 16, "msaa": 1}
})";

// Changing the blade in the path panel: the combo opened and the knife
// chosen with the mouse hands the path to it, the knife onto the path at its
// depth (tip 10 mm below the entry), one undo step; the plate, the path's
// structure, is not offered; undo and redo; the saved plan has the knife's path.
TEST_F(ScalpelPathWindowTest, TheBladeComboHandsThePathToAnotherMesh) {
    const std::string scene = folder + "/blade.json", shot = folder + "/blade.png";
    std::ofstream(scene) << kBladeScene;
    ViewerProcess viewer(scene, folder + "/state.json", shot);
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    nlohmann::json state = viewer.state();
    ASSERT_FALSE(state.empty()) << viewer.log();
    auto comboShown = [](const nlohmann::json& s) {
        const nlohmann::json& combo = s["scalpel_path"]["blade_combo"];
        return combo.is_array() && combo[1].get<double>() > 10.0 &&
               combo[1].get<double>() < s["window"][1].get<double>() - 200.0;  // room for its list below
    };
    for (int i = 0; i < 30 && !comboShown(state); ++i) {
        viewer.moveTo(100, 300);
        viewer.xdotool("click 5");
        state = viewer.state();
    }
    ASSERT_TRUE(comboShown(state)) << state["scalpel_path"].dump(2);
    EXPECT_EQ(state["scalpel_path"]["mesh"], "scalpel");
    const int steps = state["undo_count"].get<int>();
    auto press = [&](const nlohmann::json& at) {
        viewer.moveTo(std::round(at[0].get<double>()), std::round(at[1].get<double>()));
        // ImGui sees the pointer over the item a frame before the press: a pause between.
        viewer.xdotool("sleep 0.2 mousedown 1 sleep 0.1 mouseup 1");
    };
    press(state["scalpel_path"]["blade_combo"]);
    nlohmann::json open = viewer.state();
    const nlohmann::json& choices = open["scalpel_path"]["blade_choices"];
    ASSERT_TRUE(choices.contains("knife")) << open["scalpel_path"].dump(2);
    EXPECT_FALSE(choices.contains("plate")) << "the path's structure is offered as its blade";
    EXPECT_FALSE(choices.contains("scalpel")) << "the blade itself is offered";
    press(choices["knife"]);
    nlohmann::json changed = viewer.state();
    ASSERT_EQ(changed["scalpel_path"]["mesh"], "knife") << changed["scalpel_path"].dump(2);
    // The knife's tip (its origin) 10 mm down the path from the entry.
    const glm::dvec3 tip = tipOf(changed["scalpel_path"]["blade_transform"]);
    EXPECT_NEAR(glm::length(tip - glm::dvec3(16, 16, 50)), 0.0, 1e-9);
    EXPECT_EQ(changed["scalpel_path"]["depth"].get<double>(), 10.0);
    EXPECT_EQ(changed["undo_count"].get<int>(), steps + 1) << "one undo step";

    viewer.moveTo(600, 500);  // over the image
    viewer.key("ctrl+z");
    nlohmann::json undone = viewer.state();
    EXPECT_EQ(undone["scalpel_path"]["mesh"], "scalpel");
    EXPECT_EQ(undone["undo_count"].get<int>(), steps);
    viewer.key("ctrl+shift+z");
    EXPECT_EQ(viewer.state()["scalpel_path"]["mesh"], "knife");
    viewer.key("ctrl+s");
    EXPECT_FALSE(viewer.state()["modified"]);
    viewer.key("ctrl+q");
    EXPECT_EQ(viewer.waitForExit(), 0) << viewer.log();
    const Scene plan = loadSceneFile(scene);
    ASSERT_EQ(plan.scalpelPaths.size(), 1u);
    EXPECT_EQ(plan.scalpelPaths[0].mesh, plan.meshes[1].id);
    EXPECT_NEAR(glm::length(glm::dvec3(plan.meshes[1].transform[3]) - glm::dvec3(16, 16, 50)), 0.0, 1e-9);
    EXPECT_NEAR(glm::length(glm::dvec3(plan.meshes[0].transform[3])), 0.0, 1e-12) << "the scalpel stays where it was";
}

}  // namespace
}  // namespace dovetail
