// `render` with per-pixel lists too small for the scene: the frame is still
// complete, stderr says what was done, and the stats record it.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "tests/app/run_dovetail.h"
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

using Outcome = dovetail::test::CommandResult;
using dovetail::test::runDovetail;

// Three overlapping quads in one slab of a gel: three layers a pixel where
// the budget gives one node.
const char* kTightScene = R"({
  "volumes": [{"procedural": {"kind": "box", "dims": [16, 16, 16], "value": 1},
               "transfer_function": {"points": [[0, 0.5, 0.5, 0.5, 0.01], [1, 0.5, 0.5, 0.5, 0.01]]}}],
  "meshes": [
    {"name": "a", "procedural": {"kind": "quad", "size": [200, 200]}, "transform": {"translate": [8, 8, 8.1]},
     "color": [1, 0.5, 0.2, 0.3], "lit": false},
    {"name": "b", "procedural": {"kind": "quad", "size": [200, 200]}, "transform": {"translate": [8, 8, 8.2]},
     "color": [0.2, 0.5, 1, 0.3], "lit": false},
    {"name": "c", "procedural": {"kind": "quad", "size": [200, 200]}, "transform": {"translate": [8, 8, 8.3]},
     "color": [0.5, 1, 0.2, 0.3], "lit": false}],
  "camera": {"eye": [8, 8, 60], "center": [8, 8, 8], "fov_deg": 30},
  "render": {"width": 24, "height": 24, "slices": 4, "intra_slab_order": "per-pixel", "fragment_budget": 1}
})";

}  // namespace

TEST(PerPixelReport, OverflowIsSaidOnStderrAndInTheStats) {
    fs::path folder = fs::temp_directory_path() / ("dovetail_per_pixel_" + std::to_string(::getpid()));
    fs::create_directories(folder);
    std::ofstream(folder / "tight.json") << kTightScene;
    Outcome r = runDovetail("render " + (folder / "tight.json").string() + " -o " + (folder / "out.png").string() +
                            " --stats " + (folder / "stats.json").string());
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("per-pixel: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("drawn again"), std::string::npos) << r.output;
    nlohmann::json stats = nlohmann::json::parse(std::ifstream(folder / "stats.json"));
    EXPECT_GT(stats["fragment_overflow"].get<int>(), 0);
    EXPECT_EQ(stats["fragment_budget"].get<int>(), 1);
    EXPECT_GE(stats["fragment_budget_used"].get<int>(), 3);
    EXPECT_TRUE(stats["fragment_lists_redrawn"].get<bool>());
    EXPECT_EQ(stats["fragment_fallback"].get<std::string>(), "none");
    fs::remove_all(folder);
}
