// Issue 10's "Done when", as a new user would do it in the window: open
// sample_data/scenes/prosthesis_fit.json, drag the cranial plate with a
// handle towards the skull defect, make the bone of the CT more opaque in the
// transfer-function editor, undo a mistake, save with Ctrl+S, reopen the
// saved plan: the same plate pose, the same transfer function, the same
// picture (within 1/255: the window's framebuffer holds 8 bits a channel).
//
// The plan is a copy (the sample itself is never written), its sources named
// where the sample's are, and its plate 20 mm off the defect along the axis
// the view shows longest: the sample places the plate on the defect
// (docs/medical-data.md), so the sample's pose is where the defect is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/image_file.h"
#include "tests/ui/window_driver.h"

namespace dovetail {
namespace {

using test::ViewerProcess;
using test::VirtualDisplay;

constexpr double kOffDefectMm = 20.0;
// One sample a pixel: the CT's frames stay within the test's patience on llvmpipe.
const std::vector<std::string> kViewOptions = {"--msaa", "1"};

glm::dvec3 translation(const nlohmann::json& state) {
    const nlohmann::json& m = state.at("transform");  // row-major
    return {m[3].get<double>(), m[7].get<double>(), m[11].get<double>()};
}

// The sample with its file sources made absolute (the copy lives elsewhere)
// and the plate moved `offset` from the defect.
std::string writePlan(const std::string& folder, int axis, double offset, glm::dvec3& defect) {
    const std::string sample = std::string(DOVETAIL_SOURCE) + "/sample_data/scenes/prosthesis_fit.json";
    nlohmann::json plan = nlohmann::json::parse(std::ifstream(sample));
    for (auto* list : {&plan["volumes"], &plan["meshes"]})
        for (nlohmann::json& object : *list)
            object["file"] = std::string(DOVETAIL_SOURCE) + "/sample_data/scenes/" + object["file"].get<std::string>();
    nlohmann::json& translate = plan["meshes"][0]["transform"]["translate"];
    defect = {translate[0].get<double>(), translate[1].get<double>(), translate[2].get<double>()};
    translate[axis] = translate[axis].get<double>() + offset;
    const std::string path = folder + "/plan.json";
    std::ofstream(path) << plan.dump(2);
    return path;
}

// The largest channel difference over the image area both states leave
// uncovered, and how many pixels were compared.
double largestDifference(const nlohmann::json& a, const Image& imageA, const nlohmann::json& b, const Image& imageB,
                         size_t& compared) {
    auto covered = [](const nlohmann::json& state, int x, int y) {
        for (const nlohmann::json& box : state["covered"])
            if (x + 0.5 >= box[0].get<double>() && x + 0.5 < box[2].get<double>() && y + 0.5 >= box[1].get<double>() &&
                y + 0.5 < box[3].get<double>())
                return true;
        return false;
    };
    const int left = a["image"]["x"], width = a["image"]["width"], height = a["image"]["height"];
    double worst = 0.0;
    compared = 0;
    for (int y = 0; y < height; ++y)
        for (int x = left; x < left + width; ++x) {
            if (covered(a, x, y) || covered(b, x, y)) continue;
            ++compared;
            for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(imageA.at(x, y)[c] - imageB.at(x, y)[c])));
        }
    return worst;
}

class AcceptanceWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(display.ok()) << "no Xvfb";
        ASSERT_TRUE(std::filesystem::exists(std::string(DOVETAIL_SOURCE) + "/sample_data/generated/Cranium.inv3"))
            << "run ./run build first: it links the head CT into sample_data/generated";
        folder = test::makeTemporaryFolder("dovetail-acceptance");
        ASSERT_FALSE(folder.empty());
    }
    void TearDown() override { std::filesystem::remove_all(folder); }
    VirtualDisplay display;
    std::string folder;
};

TEST_F(AcceptanceWindowTest, PlateDraggedOntoTheDefectBoneTunedMistakeUndoneSavedAndReopenedTheSame) {
    // First, which world axis the view shows longest (its handle is the easiest to grab).
    glm::dvec3 defect;
    int axis = 0;
    {
        ViewerProcess probe(writePlan(folder, 0, 0.0, defect), folder + "/probe.json", "", kViewOptions);
        nlohmann::json state = probe.state();
        ASSERT_FALSE(state.empty()) << probe.log();
        ASSERT_EQ(state["selected_mesh"], "cranial plate");
        double longest = 0.0;
        for (int i = 0; i < 3; ++i) {
            const nlohmann::json& arrow = state["handles"]["arrows"][i];
            double length = std::hypot(arrow["tip"][0].get<double>() - arrow["start"][0].get<double>(),
                                       arrow["tip"][1].get<double>() - arrow["start"][1].get<double>());
            if (arrow["visible"] && length > longest) longest = length, axis = i;
        }
        probe.key("ctrl+q");
        EXPECT_EQ(probe.waitForExit(), 0) << probe.log();
    }
    // The plate 20 mm off the defect on the arrow's negative side: the drag goes along the arrow.
    const std::string plan = writePlan(folder, axis, -kOffDefectMm, defect);
    const std::string shot = folder + "/window.pfm";
    ViewerProcess viewer(plan, folder + "/state.json", shot, kViewOptions);
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    nlohmann::json opened = viewer.state();
    ASSERT_FALSE(opened.empty()) << viewer.log();
    ASSERT_TRUE(opened["loaded"]) << opened.dump(2);
    const glm::dvec3 start = translation(opened);
    EXPECT_NEAR(glm::length(start - defect), kOffDefectMm, 1e-9);

    // 1. Drag the arrow's shaft along itself by three quarters of its length (snapped to 1 mm).
    const nlohmann::json arrow = opened["handles"]["arrows"][axis];
    const double sx = arrow["start"][0], sy = arrow["start"][1], tx = arrow["tip"][0], ty = arrow["tip"][1];
    const double length = std::hypot(tx - sx, ty - sy);
    const double pivotX = opened["handles"]["pivot"][0], pivotY = opened["handles"]["pivot"][1];
    const double gripX = pivotX + 50.0 * (tx - sx) / length, gripY = pivotY + 50.0 * (ty - sy) / length;
    const double pixels = 0.75 * length;  // well inside the image
    viewer.drag(gripX, gripY, gripX + pixels * (tx - sx) / length, gripY + pixels * (ty - sy) / length);
    nlohmann::json dragged = viewer.state();
    ASSERT_FALSE(dragged.empty()) << viewer.log();
    const glm::dvec3 moved = translation(dragged);
    EXPECT_LT(glm::length(moved - defect), kOffDefectMm - 5.0) << "the plate did not come towards the defect";
    for (int i = 0; i < 3; ++i) {
        if (i == axis) continue;
        EXPECT_DOUBLE_EQ(moved[i], start[i]) << "an arrow moves along its axis only";
    }
    EXPECT_DOUBLE_EQ(moved[axis], std::round(moved[axis] - start[axis]) + start[axis]) << "snapped to 1 mm";
    EXPECT_EQ(dragged["undo_count"], 1);

    // 2. The bone: the point at 350 HU dragged up, so bone is more opaque.
    // The editor sits below the mesh's panel: the panel is scrolled (the
    // mouse wheel over it) until the canvas is inside the window.
    auto editorShown = [](const nlohmann::json& state) {
        const nlohmann::json& volume = state["volumes"][0];
        if (!volume.contains("canvas")) return false;
        const double top = volume["canvas"]["origin"][1], height = volume["canvas"]["size"][1];
        return top >= 0.0 && top + height <= state["window"][1].get<double>();
    };
    for (int i = 0; i < 20 && !editorShown(dragged); ++i) {
        viewer.moveTo(100, 300);
        viewer.xdotool("click 5");
        dragged = viewer.state();
    }
    ASSERT_TRUE(editorShown(dragged)) << "the transfer-function editor is not on screen: " << dragged["volumes"][0].dump();
    const nlohmann::json before = dragged["volumes"][0]["transfer_function"]["points"];
    int bone = -1;
    for (size_t i = 0; i < before.size(); ++i)
        if (before[i][0].get<double>() == 350.0) bone = static_cast<int>(i);
    ASSERT_GE(bone, 0) << before.dump();
    const double px = std::round(dragged["volumes"][0]["points"][bone][0].get<double>());
    const double py = std::round(dragged["volumes"][0]["points"][bone][1].get<double>());
    viewer.drag(px, py, px, py - 30);
    nlohmann::json tuned = viewer.state();
    const nlohmann::json after = tuned["volumes"][0]["transfer_function"]["points"];
    ASSERT_EQ(after.size(), before.size());
    EXPECT_GT(after[bone][4].get<double>(), before[bone][4].get<double>() + 0.01)
        << "bone is not more opaque; dragged from " << px << ", " << py << " in " << dragged["window"].dump() << ": "
        << dragged["volumes"][0].dump();
    EXPECT_EQ(tuned["undo_count"], 2);

    // 3. A mistake (the plate nudged away), undone.
    viewer.moveTo(pivotX, 5);  // off the handles and the editor
    viewer.key("Left");
    nlohmann::json mistaken = viewer.state();
    EXPECT_NE(translation(mistaken), moved);
    EXPECT_EQ(mistaken["undo_count"], 3);
    viewer.key("ctrl+z");
    nlohmann::json undone = viewer.state();
    EXPECT_EQ(translation(undone), moved);
    EXPECT_EQ(undone["volumes"][0]["transfer_function"]["points"], after) << "the undo took the bone edit too";

    // 4. Save; the state's screenshot is the picture to get back.
    viewer.key("ctrl+s");
    nlohmann::json saved = viewer.state();
    EXPECT_FALSE(saved["modified"]);
    ASSERT_TRUE(saved["quality"]["full"]);
    viewer.key("ctrl+q");
    EXPECT_EQ(viewer.waitForExit(), 0) << viewer.log();
    const Image savedImage = readImage(shot);

    // 5. Reopen the saved plan: the same pose, transfer function and picture.
    const std::string shotAgain = folder + "/again.pfm";
    ViewerProcess again(plan, folder + "/state2.json", shotAgain, kViewOptions);
    nlohmann::json reopened = again.state();
    ASSERT_FALSE(reopened.empty()) << again.log();
    EXPECT_FALSE(reopened["modified"]);
    EXPECT_EQ(reopened["transform"], saved["transform"]);
    EXPECT_EQ(reopened["volumes"][0]["transfer_function"], saved["volumes"][0]["transfer_function"]);
    ASSERT_EQ(reopened["image"], saved["image"]);
    again.key("ctrl+q");  // the screenshot is written after the state: read it once the viewer is gone
    EXPECT_EQ(again.waitForExit(), 0) << again.log();
    size_t compared = 0;
    const double worst = largestDifference(saved, savedImage, reopened, readImage(shotAgain), compared);
    EXPECT_GT(compared, size_t(saved["image"]["width"].get<int>() * saved["image"]["height"].get<int>() / 2));
    EXPECT_LE(worst, 1.0 / 255.0 + 1e-6) << worst * 255.0 << "/255";
}

}  // namespace
}  // namespace dovetail
