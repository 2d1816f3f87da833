// dovetail register and dovetail plan-check as a script meets them: the JSON
// they print, exit code 2 and a message naming the file and field on bad input.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/run_dovetail.h"

#include "io/plan_file.h"
#include "io/scene_file.h"

namespace fs = std::filesystem;

namespace {

using Result = dovetail::test::CommandResult;
using dovetail::test::runDovetail;

fs::path folder() {
    fs::path path = fs::temp_directory_path() / ("dovetail_planning_cli_" + std::to_string(::getpid()));
    fs::create_directories(path);
    return path;
}

fs::path write(const std::string& name, const std::string& text) {
    fs::path path = folder() / name;
    std::ofstream(path) << text;
    return path;
}

std::string pointsJson(const std::vector<glm::dvec3>& points) {
    nlohmann::json list = nlohmann::json::array();
    for (const glm::dvec3& p : points) list.push_back({p.x, p.y, p.z});
    return list.dump();
}

TEST(RegisterCommand, PrintsTheTransformMappingMovingOntoFixed) {
    const glm::dmat4 motion =
        glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(5, 6, 7)), 1.1, glm::normalize(glm::dvec3(1, 1, 0)));
    std::vector<glm::dvec3> moving = {{0, 0, 0}, {30, 0, 0}, {0, 20, 0}, {0, 0, 10}}, fixed;
    for (const glm::dvec3& p : moving) fixed.push_back(glm::dvec3(motion * glm::dvec4(p, 1.0)));
    fs::path f = write("fixed.json", pointsJson(fixed)), m = write("moving.json", pointsJson(moving));
    Result r = runDovetail("register --fixed " + f.string() + " --moving " + m.string() + " --target 0,0,100 --json");
    ASSERT_EQ(r.code, 0) << r.output;
    nlohmann::json out = nlohmann::json::parse(r.output);
    ASSERT_EQ(out["transform"].size(), 16u);
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column)
            EXPECT_NEAR(out["transform"][4 * row + column].get<double>(), motion[column][row], 1e-9)
                << row << ", " << column;
    EXPECT_LT(out["fre_mm"].get<double>(), 1e-9);
    EXPECT_EQ(out["residuals_mm"].size(), 4u);
    EXPECT_EQ(out["target"], nlohmann::json({0, 0, 100}));
    // Exact points: no localisation error to predict.
    EXPECT_LT(out["tre_mm"].get<double>(), 1e-6);

    Result text = runDovetail("register --fixed " + f.string() + " --moving " + m.string());
    EXPECT_EQ(text.code, 0);
    EXPECT_NE(text.output.find("FRE"), std::string::npos) << text.output;
    EXPECT_NE(text.output.find("expected TRE at (7.5, 5, 2.5)"), std::string::npos) << text.output;  // the centroid
}

TEST(RegisterCommand, BadInputExitsWith2NamingTheFileAndTheField) {
    fs::path good = write("good.json", "[[0,0,0],[10,0,0],[0,10,0]]");
    fs::path bad = write("bad.json", "[[0,0,0],[10,0],[0,10,0]]");
    Result r = runDovetail("register --fixed " + good.string() + " --moving " + bad.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find(bad.string() + ": [1]"), std::string::npos) << r.output;
    fs::path object = write("object.json", R"({"points": []})");
    r = runDovetail("register --fixed " + object.string() + " --moving " + good.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find(object.string() + ": (top level): expected a list of points"), std::string::npos)
        << r.output;
    fs::path line = write("line.json", "[[0,0,0],[10,0,0],[20,0,0]]");
    r = runDovetail("register --fixed " + line.string() + " --moving " + good.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("fixed points are nearly collinear"), std::string::npos) << r.output;
    fs::path two = write("two.json", "[[0,0,0],[10,0,0]]");
    r = runDovetail("register --fixed " + two.string() + " --moving " + two.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("at least 3 landmark pairs"), std::string::npos) << r.output;
    r = runDovetail("register --fixed " + (folder() / "missing.json").string() + " --moving " + good.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("missing.json: cannot be opened"), std::string::npos) << r.output;
}

TEST(PlanCheckCommand, ReportsRegistrationsAndMeasurementsOfASavedPlan) {
    dovetail::Scene scene = dovetail::parseSceneText(R"({
      "meshes": [{"name": "implant", "procedural": {"kind": "box", "size": [40, 30, 20]}}],
      "camera": {"eye": [0, 0, 200], "center": [0, 0, 0]}
    })", "scene.json", ".");
    // Exact pairs 5 mm up from the implant as it lies: the fit is that
    // shift (FRE 0), and the plan's pose is 5 mm off at every pair.
    const dovetail::ObjectId implant = scene.meshes[0].id;
    for (glm::dvec3 p : {glm::dvec3(20, 15, 10), glm::dvec3(-20, 15, 10), glm::dvec3(20, -15, -10)})
        scene.plan.landmarks.push_back({"p" + std::to_string(scene.plan.landmarks.size()), implant,
                                        p + glm::dvec3(0, 0, 5), p});
    scene.plan.measurements.push_back({"gap", {{0, 0, 0}, {3, 4, 0}}});
    scene.plan.measurements.push_back({"bend", {{10, 0, 0}, {0, 0, 0}, {0, 0, 7}}});
    fs::path plan = folder() / "plan.json";
    dovetail::savePlanFile(scene, plan.string());

    Result r = runDovetail("plan-check " + plan.string() + " --json");
    ASSERT_EQ(r.code, 0) << r.output;
    nlohmann::json out = nlohmann::json::parse(r.output);
    ASSERT_EQ(out["registrations"].size(), 1u);
    const nlohmann::json& registration = out["registrations"][0];
    EXPECT_EQ(registration["mesh"], "implant");
    EXPECT_LT(registration["fre_mm"].get<double>(), 1e-9);
    EXPECT_NEAR(registration["rms_at_pose_mm"].get<double>(), 5.0, 1e-12);
    ASSERT_EQ(registration["pairs"].size(), 3u);
    EXPECT_NEAR(registration["pairs"][2]["residual_at_pose_mm"].get<double>(), 5.0, 1e-12);
    ASSERT_EQ(out["measurements"].size(), 2u);
    EXPECT_NEAR(out["measurements"][0]["value"].get<double>(), 5.0, 1e-12);
    EXPECT_EQ(out["measurements"][1]["kind"], "angle");
    EXPECT_NEAR(out["measurements"][1]["value"].get<double>(), 90.0, 1e-12);

    Result text = runDovetail("plan-check " + plan.string());
    EXPECT_EQ(text.code, 0);
    EXPECT_NE(text.output.find("mesh 'implant'"), std::string::npos) << text.output;
    EXPECT_NE(text.output.find("gap: 5.00 mm"), std::string::npos) << text.output;

    fs::path broken = write("broken.json", R"({"camera": {"eye": [0, 0, 9], "center": [0, 0, 0]}, "landmarks": [{"name": "x"}]})");
    Result bad = runDovetail("plan-check " + broken.string());
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.output.find(broken.string() + ": landmarks[0]: expected \"mesh\""), std::string::npos) << bad.output;
}

}  // namespace
