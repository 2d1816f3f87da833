// dovetail clearance as a script meets it: the figures of a closed-form
// scene, its JSON, and exit code 2 with the file and the field for bad input.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/run_dovetail.h"

namespace fs = std::filesystem;

namespace {

// The command's exit status and its stdout and stderr together.
struct Output {
    int code;
    std::string text;
};

Output runCommand(const std::string& arguments) {
    dovetail::test::CommandResult result = dovetail::test::runDovetail(arguments);
    return {result.code, result.output};
}

// A binary sphere volume (radius 8 mm about (16, 16, 16), 1 mm voxels whose
// centres sit at half millimetres) and two sphere meshes of radius 4 above
// it. The volume's voxel columns at x, y = 15.5 and 16.5 are 1 up to z =
// 23.5 and 0 from 24.5, so its 0.5 surface crosses x = y = 16 at z = 24;
// "probe" (centred at z = 31) has its south pole 3 mm above that. "other"
// sits 2.5 mm above probe's north pole, its own south pole facing it.
fs::path sceneFile() {
    fs::path folder = fs::temp_directory_path() / ("dovetail_clearance_" + std::to_string(::getpid()));
    fs::create_directories(folder);
    fs::path path = folder / "spheres.json";
    std::ofstream(path) << R"({
  "volumes": [{"name": "bone", "procedural": {"kind": "sphere", "dims": [32, 32, 32], "value": 1, "radius": 8},
               "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.2]]}}],
  "meshes": [{"name": "probe", "procedural": {"kind": "sphere", "radius": 4, "segments": 32, "rings": 16},
              "transform": [1, 0, 0, 16, 0, 1, 0, 16, 0, 0, 1, 31, 0, 0, 0, 1]},
             {"name": "other", "procedural": {"kind": "sphere", "radius": 4, "segments": 32, "rings": 16},
              "transform": [1, 0, 0, 16, 0, 1, 0, 16, 0, 0, 1, 41.5, 0, 0, 0, 1]}],
  "camera": {"eye": [16, 16, 120], "center": [16, 16, 16], "fov_deg": 30}
})";
    return path;
}

}  // namespace

TEST(ClearanceCommand, MeshToVolumeGivesTheGapWithinHalfAVoxelDiagonal) {
    Output out = runCommand("clearance " + sceneFile().string() + " --mesh probe --volume bone --threshold 0.5 --json");
    ASSERT_EQ(out.code, 0) << out.text;
    nlohmann::json j = nlohmann::json::parse(out.text);
    // Reported distances lie in [true, true + h], h = sqrt(3) / 2 mm (docs/design.md, "Clearance").
    double h = std::sqrt(3.0) / 2.0;
    EXPECT_GE(j["minimum_mm"].get<double>(), 3.0 - 1e-9);
    EXPECT_LE(j["minimum_mm"].get<double>(), 3.0 + h);
    EXPECT_DOUBLE_EQ(j["structure_bound_mm"].get<double>(), h);
    // A point of the probe (a vertex or a centroid: within 4 mm of its centre) on its lower half.
    double x = j["mesh_point"][0], y = j["mesh_point"][1], z = j["mesh_point"][2];
    EXPECT_LE(std::hypot(x - 16, y - 16, z - 31), 4.0 + 1e-9);
    EXPECT_LT(z, 31.0);
    EXPECT_NEAR(j["structure_point"][2].get<double>(), 24.0, h);
    EXPECT_EQ(j["structure"]["volume"], "bone");
    // The probe's 32 * 15 + 2 distinct vertices (and its seam's repeats) are all counted.
    size_t counted = j["vertices"]["red"].get<size_t>() + j["vertices"]["amber"].get<size_t>() +
                     j["vertices"]["green"].get<size_t>();
    EXPECT_GE(counted, 32u * 15u + 2u);
    EXPECT_EQ(j["vertices"]["red"], 0);
}

TEST(ClearanceCommand, MeshToMeshGivesTheGapAndBandsAsAsked) {
    Output out = runCommand("clearance " + sceneFile().string() + " --mesh probe --to-mesh other --bands 3,6");
    ASSERT_EQ(out.code, 0) << out.text;
    // Pole to pole: both vertices, exactly 2.5 mm apart.
    EXPECT_NE(out.text.find("minimum 2.5000 mm"), std::string::npos) << out.text;
    EXPECT_NE(out.text.find("on the mesh (16.0000, 16.0000, 35.0000), on the structure (16.0000, 16.0000, 37.5000)"),
              std::string::npos)
        << out.text;
    EXPECT_NE(out.text.find("red (< 3.0000 mm)"), std::string::npos) << out.text;
}

// Touching (threshold 0: every voxel of the grid is structure, the probe's
// lower half inside it): the minimum is 0, and so is its lower bound, which
// read "at least -0.5518 mm" (0 less the covering radius).
TEST(ClearanceCommand, TouchingGivesZeroAndANonNegativeBound) {
    Output out = runCommand("clearance " + sceneFile().string() + " --mesh probe --volume bone --threshold 0");
    ASSERT_EQ(out.code, 0) << out.text;
    EXPECT_NE(out.text.find("minimum 0.0000 mm"), std::string::npos) << out.text;
    EXPECT_NE(out.text.find("the surface's minimum is at least 0.0000 mm (sampling)"), std::string::npos) << out.text;
}

TEST(ClearanceCommand, BadInputExitsWithTwoNamingTheFileAndTheField) {
    std::string scene = sceneFile().string();
    Output out = runCommand("clearance " + scene + " --mesh nothing --to-mesh other");
    EXPECT_EQ(out.code, 2);
    EXPECT_NE(out.text.find(scene + ": --mesh: no mesh named 'nothing' (the scene has 'probe', 'other')"),
              std::string::npos)
        << out.text;
    out = runCommand("clearance " + scene + " --mesh probe --volume bone --threshold 5");
    EXPECT_EQ(out.code, 2);
    EXPECT_NE(out.text.find(scene + ": --threshold: no voxel of volume 'bone' is at or above 5"), std::string::npos)
        << out.text;
    out = runCommand("clearance " + scene + " --mesh probe --volume bone");
    EXPECT_EQ(out.code, 2);
    EXPECT_NE(out.text.find("--volume needs --threshold T"), std::string::npos) << out.text;
    out = runCommand("clearance " + scene + " --mesh probe --to-mesh other --bands 5,2");
    EXPECT_EQ(out.code, 2);
    EXPECT_NE(out.text.find("--bands: expected RED,AMBER"), std::string::npos) << out.text;
    out = runCommand("clearance missing.json --mesh probe --to-mesh other");
    EXPECT_EQ(out.code, 2);
    EXPECT_NE(out.text.find("missing.json"), std::string::npos) << out.text;
}

// plan-check reports the plan's clearance and scalpel-path set-ups: the same
// spheres, with "other" as the blade lowered along the z axis onto the bone.
TEST(PlanCheckCommand, ReportsTheClearancesAndScalpelPathsOfAPlan) {
    fs::path plan = sceneFile().parent_path() / "planned.json";
    nlohmann::json scene = nlohmann::json::parse(std::ifstream(sceneFile()));
    scene["clearances"] = {{{"mesh", "probe"}, {"volume", "bone"}, {"threshold", 0.5}},
                           {{"mesh", "probe"}, {"to_mesh", "other"}}};
    scene["scalpel_paths"] = {{{"mesh", "other"}, {"entry", {16, 16, 60}}, {"target", {16, 16, 24.5}},
                               {"volume", "bone"}, {"threshold", 0.5}, {"margin", 2}, {"profile_samples", 256}}};
    std::ofstream(plan) << scene.dump();
    Output out = runCommand("plan-check " + plan.string() + " --json");
    ASSERT_EQ(out.code, 0) << out.text;
    nlohmann::json j = nlohmann::json::parse(out.text);
    const double h = std::sqrt(3.0) / 2.0;  // the distance field's bound, as above
    ASSERT_EQ(j["clearances"].size(), 2u);
    EXPECT_GE(j["clearances"][0]["minimum_mm"].get<double>(), 3.0 - 1e-9);
    EXPECT_LE(j["clearances"][0]["minimum_mm"].get<double>(), 3.0 + h);
    EXPECT_NEAR(j["clearances"][1]["minimum_mm"].get<double>(), 2.5, 1e-9);  // pole to pole, exact
    // The blade (a radius 4 sphere about its tip) at depth d has its centre at
    // z = 60 - d, 60 - d - 16 from the bone's centre: the gap between the two
    // spheres is 32 - d, under the 2 mm margin from d = 30. Reported distances
    // exceed the true ones by at most h plus nothing (the pole is a vertex),
    // so the first depth under the margin is at most h later, and the depth
    // sampling and bisection place it within the profile's sampling bound.
    ASSERT_EQ(j["scalpel_paths"].size(), 1u);
    const nlohmann::json& path = j["scalpel_paths"][0];
    ASSERT_TRUE(path["first_depth_under_margin_mm"].is_number()) << path.dump();
    double first = path["first_depth_under_margin_mm"].get<double>();
    double slack = path["sampling_bound_mm"].get<double>() + 1e-6;
    EXPECT_GE(first, 30.0 - slack);
    EXPECT_LE(first, 30.0 + h + slack);
    EXPECT_EQ(path["profile"].size(), 256u);

    Output text = runCommand("plan-check " + plan.string());
    EXPECT_EQ(text.code, 0);
    EXPECT_NE(text.text.find("clearances:\n  clearance of mesh 'probe'"), std::string::npos) << text.text;
    EXPECT_NE(text.text.find("scalpel paths:\n"), std::string::npos) << text.text;
}
