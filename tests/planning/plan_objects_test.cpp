// Landmarks and measurements in the saved plan; a registration from picked
// pairs applied as one command; measurement values against closed forms.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "edit/document.h"
#include "edit/plan_commands.h"
#include "io/input_error.h"
#include "io/plan_file.h"
#include "io/scene_file.h"
#include "planning/landmark_fit.h"
#include "planning/measurements.h"

namespace dovetail {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
    fs::path folder = fs::temp_directory_path() / ("dovetail_planning_" + std::to_string(::getpid())) / name;
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder;
}

const char* kScene = R"({
  "volumes": [{"name": "ct", "procedural": {"kind": "sphere", "dims": [8, 8, 8]},
               "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]]}}],
  "meshes": [{"name": "implant", "procedural": {"kind": "box", "size": [40, 30, 20]}},
             {"name": "screw", "procedural": {"kind": "box", "size": [2, 2, 10]}}],
  "camera": {"eye": [0, 0, 200], "center": [0, 0, 0]}
})";

// Where the implant should go: its landmarks at the pose T.
glm::dmat4 targetPose() {
    return glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(15, -8, 40)), 0.4, glm::dvec3(0, 0.6, 0.8));
}

Scene sceneWithPlan() {
    Scene scene = parseSceneText(kScene, "scene.json", ".");
    const ObjectId implant = scene.meshes[0].id;
    const std::vector<glm::dvec3> corners = {{20, 15, 10}, {-20, 15, 10}, {20, -15, 10}, {-20, -15, -10}};
    for (size_t k = 0; k < corners.size(); ++k)
        scene.plan.landmarks.push_back({"corner " + std::to_string(k), implant,
                                        glm::dvec3(targetPose() * glm::dvec4(corners[k], 1.0)), corners[k]});
    scene.plan.measurements.push_back({"gap", {{0, 0, 0}, {3, 4, 0}}});
    scene.plan.measurements.push_back({"bend", {{10, 0, 0}, {0, 0, 0}, {0, 0, 7}}});
    return scene;
}

TEST(PlanObjects, AreSavedWithThePlanAndReadBackEqual) {
    fs::path folder = scratch("saved");
    Scene scene = sceneWithPlan();
    savePlanFile(scene, (folder / "plan.json").string());
    Scene loaded = loadSceneFile((folder / "plan.json").string());
    EXPECT_EQ(loaded.plan, scene.plan);
    EXPECT_EQ(loaded.plan.landmarks[2].fixed, scene.plan.landmarks[2].fixed);  // to the bit
}

std::string loadError(const std::string& text) {
    fs::path path = scratch("bad") / "plan.json";
    std::ofstream(path) << text;
    try {
        loadSceneFile(path.string());
    } catch (const InputError& error) {
        return error.what();
    }
    return "no error";
}

TEST(PlanObjects, BadListsNameTheFileAndTheField) {
    std::string base = std::string(kScene);
    base.pop_back();  // the closing brace
    while (base.back() != '}') base.pop_back();
    auto withList = [&](const std::string& list) { return base + ",\n" + list + "}"; };
    std::string unknownMesh = loadError(withList(
        R"("landmarks": [{"name": "a", "mesh": "femur", "fixed": [0, 0, 0], "moving": [0, 0, 0]}])"));
    EXPECT_NE(unknownMesh.find("plan.json: landmarks[0].mesh: no mesh named 'femur'"), std::string::npos)
        << unknownMesh;
    std::string twice = loadError(withList(R"("measurements": [{"name": "m", "points": [[0,0,0],[1,0,0]]},
                                                               {"name": "m", "points": [[0,0,0],[2,0,0]]}])"));
    EXPECT_NE(twice.find("measurements[1].name"), std::string::npos) << twice;
    std::string four = loadError(withList(R"("measurements": [{"name": "m", "points": [[0,0,0],[1,0,0],[2,0,0],[3,0,0]]}])"));
    EXPECT_NE(four.find("measurements[0].points: expected 2 points"), std::string::npos) << four;
    std::string missing = loadError(withList(R"("landmarks": [{"name": "a", "mesh": "implant", "fixed": [0, 0, 0]}])"));
    EXPECT_NE(missing.find("landmarks[0]: expected \"moving\""), std::string::npos) << missing;
}

// The pairs picked at the target pose, the mesh elsewhere: the registration
// command puts it at the target pose, and the pairs' residuals at the pose
// become those of the fit (0 for exact pairs).
TEST(PlanObjects, ARegistrationCommandPutsTheMeshWhereItsLandmarksSay) {
    Document document(sceneWithPlan());
    const ObjectId implant = document.scene().meshes[0].id;
    ASSERT_EQ(residualsAtCurrentPose(document.scene(), implant).size(), 4u);
    EXPECT_GT(residualsAtCurrentPose(document.scene(), implant)[0], 1.0);
    LandmarkFit fit = fitMeshLandmarks(document.scene(), implant, RegistrationKind::Rigid);
    EXPECT_EQ(fit.names.size(), 4u);
    EXPECT_LT(fit.result.fre, 1e-9);
    ASSERT_TRUE(document.execute(std::make_unique<SetMeshRegistration>(implant, fit.result.movingToFixed)));
    for (double residual : residualsAtCurrentPose(document.scene(), implant)) EXPECT_LT(residual, 1e-9);
    // The implant's centre (its box's centre, the local origin) lands where the target pose puts it.
    glm::dvec3 centre(document.scene().meshes[0].transform * glm::dvec4(fit.meshCentre, 1.0));
    EXPECT_LT(glm::length(centre - glm::dvec3(15, -8, 40)), 1e-9);
    document.undo();
    EXPECT_EQ(document.scene().meshes[0].transform, glm::dmat4(1.0));
    // The screw has no pairs: refused, naming it.
    try {
        fitMeshLandmarks(document.scene(), document.scene().meshes[1].id, RegistrationKind::Rigid);
        FAIL();
    } catch (const RegistrationError& error) {
        EXPECT_NE(std::string(error.what()).find("mesh 'screw'"), std::string::npos) << error.what();
    }
}

TEST(Measurements, DistancesAndAnglesFromClosedForms) {
    EXPECT_DOUBLE_EQ(measurementValue({"d", {{1, 2, 3}, {4, 6, 3}}}), 5.0);
    EXPECT_NEAR(measurementValue({"a", {{10, 0, 0}, {0, 0, 0}, {0, 0, 7}}}), 90.0, 1e-12);
    EXPECT_NEAR(measurementValue({"a", {{1, 0, 0}, {0, 0, 0}, {-1, 0, 0}}}), 180.0, 1e-12);
    EXPECT_NEAR(measurementValue({"a", {{1, 0, 0}, {0, 0, 0}, {1, 1, 0}}}), 45.0, 1e-12);
    // Near 0 degrees: 1e-6 rad, kept to double precision by atan2.
    EXPECT_NEAR(measurementValue({"a", {{1, 0, 0}, {0, 0, 0}, {1, 1e-6, 0}}}), glm::degrees(1e-6), 1e-15);
    EXPECT_TRUE(std::isnan(measurementValue({"a", {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}}})));
    EXPECT_EQ(measurementText({"gap", {{0, 0, 0}, {3, 4, 0}}}), "gap: 5.00 mm");
}

}  // namespace
}  // namespace dovetail
