// The interactive quality in the window, driven by real X input: started
// with --max-error, the view says each frame's estimated RMSE by the error
// model fitted then (idle and while dragging), and the drag's frames teach
// the time model (ui/interactive_quality.h). Timing itself is not asserted
// here (the machine's load decides it; tests/ui/interactive_quality_test.cpp
// checks the choices against a made-up renderer).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "tests/ui/window_driver.h"

namespace dovetail {
namespace {

using test::ViewerProcess;
using test::VirtualDisplay;

// The error model's c / slices^p, as the viewer computes it (render/quality_model.h).
double modelled(const nlohmann::json& state, int slices) {
    return state["error_model"]["c"].get<double>() / std::pow(double(slices), state["error_model"]["p"].get<double>());
}

TEST(InteractiveQualityWindowTest, FramesSayTheirEstimatedErrorAndDragsTeachTheTimeModel) {
    VirtualDisplay display;
    ASSERT_TRUE(display.ok()) << "no Xvfb";
    const std::string folder = test::makeTemporaryFolder("dovetail-interactive");
    ASSERT_FALSE(folder.empty());
    // The skull phantom (slicing errs on it by a first-order amount), small;
    // a target no drag frame of this scene reaches at its idle slices on llvmpipe.
    const std::string scene = std::string(DOVETAIL_SOURCE) + "/sample_data/scenes/phantom_implant.json";
    ViewerProcess viewer(scene, folder + "/state.json", "",
                         {"--width", "240", "--height", "240", "--max-error", "0.02", "--target-ms", "5"});
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    nlohmann::json idle = viewer.state();
    ASSERT_FALSE(idle.empty()) << viewer.log();
    ASSERT_TRUE(idle.contains("error_model")) << idle.dump(2);
    EXPECT_GT(idle["error_model"]["c"].get<double>(), 0.0);
    EXPECT_GT(idle["error_model"]["p"].get<double>(), 0.0);
    ASSERT_TRUE(idle["quality"]["full"]);
    const int idleSlices = idle["quality"]["slices"];
    // The same formula on the same doubles: equal but for pow's last bit.
    EXPECT_NEAR(idle["quality"]["estimated_rmse"].get<double>(), modelled(idle, idleSlices), 1e-12);
    EXPECT_EQ(idle["last_interactive"]["frame_ms"], 0.0) << "no drag yet";

    // An orbit (or a handle's turn: either is a drag) across the image.
    const double left = idle["image"]["x"], width = idle["image"]["width"];
    viewer.drag(left + 0.2 * width, 0.15 * width, left + 0.8 * width, 0.4 * width);
    nlohmann::json after = viewer.state();
    ASSERT_FALSE(after.empty()) << viewer.log();
    EXPECT_TRUE(after["quality"]["full"]);
    const nlohmann::json& drag = after["last_interactive"];
    ASSERT_GT(drag["frame_ms"].get<double>(), 0.0) << "no frame was drawn during the drag: " << after.dump(2);
    const int dragSlices = drag["slices"];
    EXPECT_LT(dragSlices, idleSlices) << "a 5 ms target at the idle slices: " << drag.dump();
    ASSERT_TRUE(drag.contains("estimated_rmse")) << drag.dump();
    EXPECT_NEAR(drag["estimated_rmse"].get<double>(), modelled(after, dragSlices), 1e-12);
    EXPECT_GT(drag["estimated_rmse"].get<double>(), after["quality"]["estimated_rmse"].get<double>());
    // The drag's frames, at one sample, are what the model was fitted to.
    EXPECT_GT(after["time_model"]["b_ms_per_slice_pixel"].get<double>(), 0.0);
    EXPECT_GE(after["time_model"]["a_ms"].get<double>(), 0.0);
    EXPECT_EQ(after["time_model"]["target_ms"], 5.0);
    std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace dovetail
