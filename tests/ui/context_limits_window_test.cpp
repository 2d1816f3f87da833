// The viewer against its window context's limits (render/context_limits.h),
// as dovetail render is: the command line asking more samples than the
// context gives exits with 2 and the reason before a window shows; a plan
// asking more opens, drawn at the limit, and the window says so.
// llvmpipe, which these tests run on, gives 4 samples a pixel (fewer than 16).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/ui/window_driver.h"

namespace dovetail {
namespace {

using test::ViewerProcess;
using test::VirtualDisplay;

std::string planAsking(const std::string& folder, int msaa) {
    const std::string path = folder + "/plan.json";
    std::ofstream(path) << R"({
  "volumes": [{"name": "gel", "procedural": {"kind": "box", "dims": [16, 16, 16], "spacing": [4, 4, 4], "value": 1},
               "transform": {"translate": [-32, -32, -32]},
               "transfer_function": {"points": [[0, 0.2, 0.5, 1.0, 0.01], [1, 0.2, 0.5, 1.0, 0.01]]}}],
  "meshes": [{"name": "plate", "procedural": {"kind": "box", "size": [30, 20, 4]}, "color": [1.0, 0.7, 0.2, 0.6]}],
  "camera": {"eye": [0, 0, 200], "center": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 30},
  "render": {"width": 200, "height": 200, "slices": 16, "msaa": )"
                        << msaa << "}\n}\n";
    return path;
}

class ContextLimitsWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(display.ok()) << "no Xvfb";
        folder = test::makeTemporaryFolder("dovetail-limits");
        ASSERT_FALSE(folder.empty());
    }
    void TearDown() override { std::filesystem::remove_all(folder); }
    VirtualDisplay display;
    std::string folder;
};

TEST_F(ContextLimitsWindowTest, CommandLineBeyondTheContextExitsWith2BeforeTheWindowShows) {
    ViewerProcess viewer(planAsking(folder, 1), folder + "/state.json", "", {"--msaa", "16"});
    EXPECT_TRUE(viewer.window().empty()) << "a window was shown";
    EXPECT_EQ(viewer.waitForExit(), 2) << viewer.log();
    const std::string log = viewer.log();
    EXPECT_NE(log.find("msaa 16: the GL context ("), std::string::npos) << log;
    EXPECT_NE(log.find("samples per pixel"), std::string::npos) << log;
}

TEST_F(ContextLimitsWindowTest, APlanAskingMoreOpensAtTheLimitAndSaysSo) {
    ViewerProcess viewer(planAsking(folder, 16), folder + "/state.json");
    ASSERT_FALSE(viewer.window().empty()) << viewer.log();
    nlohmann::json state = viewer.state();
    ASSERT_FALSE(state.empty()) << viewer.log();
    EXPECT_TRUE(state["loaded"]) << state.dump(2);
    EXPECT_TRUE(state["errors"].empty()) << state.dump(2);
    const int drawn = state["quality"]["msaa"];
    EXPECT_LT(drawn, 16);
    EXPECT_GE(drawn, 1);
    bool said = false;
    for (const std::string warning : state["warnings"])
        said = said || (warning.rfind("render.msaa 16: the GL context (", 0) == 0 &&
                        warning.find("drawn with " + std::to_string(drawn)) != std::string::npos);
    EXPECT_TRUE(said) << state["warnings"].dump(2);
    viewer.key("ctrl+q");
    EXPECT_EQ(viewer.waitForExit(), 0) << viewer.log();
}

}  // namespace
}  // namespace dovetail
