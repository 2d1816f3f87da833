// Saving the plan: every field reads back equal, doubles exactly, file names
// rewritten to resolve from the plan's folder, written whole or not at all;
// and the plan's own keys read with errors naming the field.
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "edit/document.h"
#include "edit/scene_commands.h"
#include "io/input_error.h"
#include "io/plan_file.h"
#include "io/scene_file.h"
#include "scene/transform.h"
#include "tests/io/plan_test_files.h"
#include "tests/io/scene_difference.h"

using namespace dovetail;
using namespace dovetail::testing;
namespace fs = std::filesystem;

namespace {

nlohmann::json readJson(const fs::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

std::string fileText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The scene as the test study gives it, edited through a document in every
// way a command can.
void editEverything(Document& document) {
    const Scene& scene = document.scene();
    ObjectId ct = scene.volumes[0].id, shell = scene.volumes[1].id;
    ObjectId plate = scene.meshes[0].id, pin = scene.meshes[1].id, ring = scene.meshes[2].id;
    document.execute(std::make_unique<SetMeshPose>(plate, composeTransform({1.0 / 3, -2.5e-7, 1e5 + 0.1},
                                                                            {12.3, -45.6, 78.9}, {1, 1, 1})));
    document.execute(std::make_unique<SetMeshAppearance>(pin, MeshAppearance{{0.1f, 0.2f, 0.3f, 0.7f}, true}));
    document.execute(std::make_unique<SetMeshVisibility>(ring, false));
    TransferFunction function = scene.volumes[0].transfer;
    function.points.insert(function.points.begin() + 1, {123.456, {0.5, 0.25, 0.125, 0.0625}});
    function.unitDistance = 0.7;
    document.execute(std::make_unique<SetVolumeTransferFunction>(ct, function));
    document.execute(std::make_unique<SetVolumeVisibility>(shell, false));
    document.execute(std::make_unique<SetVolumeOpacityScale>(ct, 0.37));
    document.execute(std::make_unique<SetVolumeShading>(ct, VolumeShading{true, 0.125, 0.7, 0.05, 33.0}));
    RenderSettings settings = scene.render;
    settings.msaa = 4;
    settings.intraSlabOrder = IntraSlabOrder::Adaptive;
    settings.adaptiveTolerance = 0.01;
    settings.attenuationCorrection = false;
    settings.fragmentBudget = 12;
    settings.slabAssignment = SlabAssignment::ActiveList;
    document.execute(std::make_unique<SetRenderSettings>(settings));
    Camera camera = scene.camera;
    camera.projection = Projection::Orthographic;
    camera.orthoHeight = 55.5;
    camera.fovDegrees = 21;  // kept although orthographic
    camera.eye = {-10, 7, 33};
    document.execute(std::make_unique<SetCamera>(camera));
}

TEST(PlanFile, ReadsBackEqualInEveryField) {
    fs::path root = planScratch("equal");
    Document document(loadSceneFile(writePlanTestStudy(root)));
    editEverything(document);
    fs::path plan = root / "scenes" / "plan.json";
    savePlanFile(document.scene(), plan.string());
    Scene loaded = loadSceneFile(plan.string());
    EXPECT_EQ(sceneDifference(loaded, document.scene()), "");
    // The same folder: the names as the scene file wrote them.
    nlohmann::json written = readJson(plan);
    EXPECT_EQ(written["volumes"][0]["file"], "../data/ct.json");
    EXPECT_EQ(written["meshes"][0]["file"], "../meshes/plate.stl");
    EXPECT_EQ(written["meshes"][0]["units"], "cm");
    EXPECT_EQ(written["meshes"][1]["triangles"].size(), 12u);
    EXPECT_EQ(written["volumes"][1]["procedural"]["radius"], 5.0);
    // What the edits set, seen in the file read back (not only through ==).
    EXPECT_FALSE(loaded.meshes[2].visible);
    EXPECT_FALSE(loaded.volumes[1].visible);
    EXPECT_EQ(loaded.volumes[0].opacityScale, 0.37);
    EXPECT_EQ(loaded.volumes[0].shading, (VolumeShading{true, 0.125, 0.7, 0.05, 33.0}));
    EXPECT_FALSE(written["volumes"][1].contains("shading"));  // unshaded: not written
    EXPECT_EQ(loaded.volumes[0].transfer.points.size(), 3u);
    EXPECT_EQ(loaded.camera.projection, Projection::Orthographic);
    EXPECT_EQ(loaded.camera.fovDegrees, 21.0);
    EXPECT_EQ(loaded.render.slabAssignment, SlabAssignment::ActiveList);
    EXPECT_EQ(loaded.meshes[0].id, document.scene().meshes[0].id);
    EXPECT_TRUE(loaded.meshes[1].lit);
    // A plan of the plan is the same text.
    savePlanFile(loaded, (root / "scenes" / "plan2.json").string());
    EXPECT_EQ(fileText(root / "scenes" / "plan2.json"), fileText(plan));
}

double randomDouble(std::mt19937_64& random, double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(random);
}

// Any double: a random mantissa at a random binary exponent, of either sign.
double anyDouble(std::mt19937_64& random, int lowExponent, int highExponent) {
    double mantissa = randomDouble(random, 1.0, 2.0);
    int exponent = std::uniform_int_distribution<int>(lowExponent, highExponent)(random);
    return (random() & 1 ? -1.0 : 1.0) * std::ldexp(mantissa, exponent);
}

TEST(PlanFile, DoublesReadBackBitForBit) {
    fs::path root = planScratch("doubles");
    Scene scene = loadSceneFile(writePlanTestStudy(root));
    std::mt19937_64 random(20240611);
    for (Mesh& mesh : scene.meshes) {
        for (int column = 0; column < 4; ++column)
            for (int row = 0; row < 3; ++row) mesh.transform[column][row] = anyDouble(random, -30, 8);
        mesh.color = glm::vec4(float(randomDouble(random, 0, 1)), float(randomDouble(random, 0, 1)),
                               float(randomDouble(random, 0, 1)), float(randomDouble(random, 0, 1)));
    }
    // Any doubles within the scene file's limits (docs/scene-format.md): world
    // coordinates within 1e12 mm (4 * 2^9 * 2^25 < 1e11), fov 1 to 170 degrees,
    // up away from the view direction.
    Mesh& pin = scene.meshes[1];  // its triangles are in the plan
    for (glm::dvec3& p : pin.positions)
        p = {anyDouble(random, -40, 24), anyDouble(random, -40, 24), 1e5 + randomDouble(random, 0, 1)};
    pin.normals.clear();
    computeSmoothNormals(pin);  // as reading them computes them
    for (Volume& volume : scene.volumes) {
        double scalar = -1e6;
        for (TransferPoint& point : volume.transfer.points) {
            scalar += std::abs(anyDouble(random, -20, 19));
            point.scalar = scalar;
            for (int c = 0; c < 4; ++c) point.rgba[c] = randomDouble(random, 0, 1);
        }
        volume.transfer.unitDistance = std::abs(anyDouble(random, -10, 10));
        volume.opacityScale = std::abs(anyDouble(random, -1074, 1023));  // denormals to the largest
        volume.shading = {true, randomDouble(random, 0, 10), randomDouble(random, 0, 10), randomDouble(random, 0, 10),
                          randomDouble(random, 1, 1000)};
        volume.transform[3] = glm::dvec4(anyDouble(random, -30, 30), anyDouble(random, -30, 30), 0.1 + 0.2, 1.0);
    }
    scene.camera.eye = {anyDouble(random, -30, 30), -0.0, 5e-324};
    scene.camera.center = {anyDouble(random, -30, 30), std::nextafter(1e12, 0.0), 1e5 + 1e-11};
    scene.camera.up = {anyDouble(random, -30, 30), anyDouble(random, -30, -20), anyDouble(random, -30, 30)};
    scene.camera.fovDegrees = randomDouble(random, 1, 170);
    scene.camera.orthoHeight = std::abs(anyDouble(random, -30, 30));
    scene.background = {randomDouble(random, 0, 1), randomDouble(random, 0, 1), randomDouble(random, 0, 1)};
    scene.render.adaptiveTolerance = std::abs(anyDouble(random, -30, 0));
    fs::path plan = root / "scenes" / "plan.json";
    savePlanFile(scene, plan.string());
    Scene loaded = loadSceneFile(plan.string());
    EXPECT_EQ(sceneDifference(loaded, scene), "");
    // == holds -0 equal to 0; the bits must match too.
    EXPECT_TRUE(std::signbit(loaded.camera.eye.y));
    for (size_t m = 0; m < scene.meshes.size(); ++m)
        EXPECT_EQ(std::memcmp(&loaded.meshes[m].transform, &scene.meshes[m].transform, sizeof(glm::dmat4)), 0);
}

// The scene read back from a plan elsewhere: equal but for where its names start.
Scene withSourcesOf(Scene scene, const Scene& other) {
    for (size_t i = 0; i < scene.volumes.size(); ++i) scene.volumes[i].source = other.volumes[i].source;
    for (size_t i = 0; i < scene.meshes.size(); ++i) scene.meshes[i].source = other.meshes[i].source;
    return scene;
}

fs::path resolvedFile(const SourceFile& file) { return fs::path(file.directory) / file.name; }

TEST(PlanFile, RelativeNamesAreRewrittenForAPlanInAnotherFolder) {
    fs::path root = planScratch("elsewhere");
    Document document(loadSceneFile(writePlanTestStudy(root)));
    editEverything(document);
    fs::path plan = root / "plans" / "week 2" / "plan.json";
    fs::create_directories(plan.parent_path());
    savePlanFile(document.scene(), plan.string());
    nlohmann::json written = readJson(plan);
    EXPECT_EQ(written["volumes"][0]["file"], "../../data/ct.json");
    EXPECT_EQ(written["meshes"][0]["file"], "../../meshes/plate.stl");
    Scene loaded = loadSceneFile(plan.string());
    EXPECT_EQ(sceneDifference(withSourcesOf(loaded, document.scene()), document.scene()), "");
    EXPECT_TRUE(fs::equivalent(resolvedFile(loaded.volumes[0].source.file), root / "data" / "ct.json"));
    EXPECT_TRUE(fs::equivalent(resolvedFile(loaded.meshes[0].source.file), root / "meshes" / "plate.stl"));
    EXPECT_EQ(loaded.volumes[0].voxels, document.scene().volumes[0].voxels);
    EXPECT_EQ(loaded.meshes[0].positions, document.scene().meshes[0].positions);
}

TEST(PlanFile, AbsoluteNamesStayAbsolute) {
    fs::path root = planScratch("absolute");
    writePlanTestStudy(root);
    std::string absolute = (root / "meshes" / "plate.stl").string();
    std::ofstream(root / "scenes" / "absolute.json")
        << R"({"meshes": [{"file": ")" << absolute << R"("}], "camera": {"eye": [0, 0, 9], "center": [0, 0, 0]}})";
    Scene scene = loadSceneFile((root / "scenes" / "absolute.json").string());
    fs::path plan = root / "plan.json";
    savePlanFile(scene, plan.string());
    EXPECT_EQ(readJson(plan)["meshes"][0]["file"], absolute);
}

// Folders are walked as the system walks them: through a linked folder, ".."
// leaves the link's target. The data's own link stays the link.
TEST(PlanFile, NamesFollowLinkedFoldersButKeepALinkedFile) {
    fs::path root = planScratch("links");
    writePlanTestStudy(root);
    fs::create_directories(root / "plans");
    fs::create_directories(root / "deep");
    fs::create_directory_symlink(root / "plans", root / "deep" / "alias");
    fs::create_symlink(root / "meshes" / "plate.stl", root / "data" / "plate link.stl");
    std::string text = kPlanTestScene;
    text.replace(text.find("../meshes/plate.stl"), std::strlen("../meshes/plate.stl"), "../data/plate link.stl");
    std::ofstream(root / "scenes" / "linked.json") << text;
    Scene scene = loadSceneFile((root / "scenes" / "linked.json").string());
    fs::path plan = root / "deep" / "alias" / "plan.json";  // really ROOT/plans/plan.json
    savePlanFile(scene, plan.string());
    nlohmann::json written = readJson(plan);
    EXPECT_EQ(written["volumes"][0]["file"], "../data/ct.json");
    EXPECT_EQ(written["meshes"][0]["file"], "../data/plate link.stl");
    Scene loaded = loadSceneFile(plan.string());
    EXPECT_EQ(sceneDifference(withSourcesOf(loaded, scene), scene), "");
}

TEST(PlanFile, WrittenWholeOrNotAtAll) {
    fs::path root = planScratch("whole");
    Scene scene = loadSceneFile(writePlanTestStudy(root));
    fs::path plan = root / "plan.json";
    savePlanFile(scene, plan.string());
    const std::string before = fileText(plan);
    Scene unsaveable = scene;
    unsaveable.volumes.emplace_back().name = "built";  // voxels made by code: nothing to reference
    try {
        savePlanFile(unsaveable, plan.string());
        FAIL() << "wrote a volume it cannot reference";
    } catch (const InputError& error) {
        EXPECT_EQ(error.file(), plan.string());
        EXPECT_EQ(error.field(), "volumes[2]");
        EXPECT_NE(std::string(error.what()).find("'built' was built in memory"), std::string::npos);
    }
    EXPECT_EQ(fileText(plan), before);
    EXPECT_THROW(savePlanFile(scene, (root / "no such folder" / "plan.json").string()), InputError);
    EXPECT_FALSE(fs::exists(root / "no such folder"));
    size_t files = 0;
    for (const auto& entry : fs::directory_iterator(root)) files += entry.is_regular_file();
    EXPECT_EQ(files, 1u);  // the plan, no temporary left behind
}

TEST(PlanFile, AMeshBuiltInMemoryIsWrittenAsItsTriangles) {
    fs::path root = planScratch("memory");
    Scene scene;
    Mesh& mesh = scene.meshes.emplace_back();
    mesh.name = "made";
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0.5}};
    scene.camera.center = {0, 0, 0};
    savePlanFile(scene, (root / "plan.json").string());
    Scene loaded = loadSceneFile((root / "plan.json").string());
    EXPECT_EQ(loaded.meshes[0].positions, mesh.positions);
    EXPECT_EQ(loaded.meshes[0].source.kind, MeshSource::Kind::Triangles);
    EXPECT_EQ(loaded.meshes[0].id, 1u);  // it had none: given on reading
}

// The plan's keys in a scene file.
std::string errorOf(const std::string& text) {
    try {
        parseSceneText(text, "plan.json", ".");
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}
const std::string kCamera = R"("camera": {"eye": [0, 0, 10], "center": [0, 0, 0]})";
const std::string kBox = R"("procedural": {"kind": "box", "dims": [2, 2, 2]}, "transfer_function": {"points": [[0, 0, 0, 0, 0]]})";
const std::string kQuad = R"("procedural": {"kind": "quad"})";

TEST(PlanKeys, IdsVisibilityAndOpacityScaleAreRead) {
    Scene scene = parseSceneText("{" + kCamera + R"(, "volumes": [{"id": 7, "visible": false, "opacity_scale": 0.25, )" +
                                     kBox + R"(}, {)" + kBox + R"(}], "meshes": [{"visible": false, )" + kQuad +
                                     R"(}, {"id": 3, )" + kQuad + "}]}",
                                 "plan.json", ".");
    EXPECT_EQ(scene.volumes[0].id, 7u);
    EXPECT_FALSE(scene.volumes[0].visible);
    EXPECT_EQ(scene.volumes[0].opacityScale, 0.25);
    EXPECT_TRUE(scene.volumes[1].visible);
    EXPECT_EQ(scene.volumes[1].opacityScale, 1.0);
    EXPECT_EQ(scene.volumes[1].id, 8u);  // after the largest given
    EXPECT_FALSE(scene.meshes[0].visible);
    EXPECT_EQ(scene.meshes[0].id, 9u);
    EXPECT_EQ(scene.meshes[1].id, 3u);
}

TEST(PlanKeys, ProjectionLetsAPlanKeepBothFieldOfViewAndHeight) {
    Scene scene = parseSceneText(
        R"({"camera": {"eye": [0, 0, 10], "center": [0, 0, 0], "projection": "perspective", "fov_deg": 20, "ortho_height": 70}})",
        "plan.json", ".");
    EXPECT_EQ(scene.camera.projection, Projection::Perspective);
    EXPECT_EQ(scene.camera.fovDegrees, 20.0);
    EXPECT_EQ(scene.camera.orthoHeight, 70.0);
    scene = parseSceneText(R"({"camera": {"eye": [0, 0, 10], "center": [0, 0, 0], "projection": "orthographic"}})",
                           "plan.json", ".");
    EXPECT_EQ(scene.camera.projection, Projection::Orthographic);
}

TEST(PlanKeys, BadValuesNameTheField) {
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "volumes": [{"id": 4, )" + kBox + R"(}], "meshes": [{"id": 4, )" + kQuad + "}]}"),
              "plan.json: meshes[0].id: id 4 is already used by volumes[0]");
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "meshes": [{"id": 0, )" + kQuad + "}]}"),
              "plan.json: meshes[0].id: expected an integer from 1 to 2147483647");
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "meshes": [{"id": 2.5, )" + kQuad + "}]}"),
              "plan.json: meshes[0].id: expected an integer");
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "meshes": [{"visible": "yes", )" + kQuad + "}]}"),
              "plan.json: meshes[0].visible: expected true or false");
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "volumes": [{"opacity_scale": -1, )" + kBox + "}]}"),
              "plan.json: volumes[0].opacity_scale: expected a number of at least 0");
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "volumes": [{"visible": 1, )" + kBox + "}]}"),
              "plan.json: volumes[0].visible: expected true or false");
    EXPECT_EQ(errorOf(R"({"camera": {"eye": [0, 0, 10], "center": [0, 0, 0], "projection": "fisheye"}})"),
              "plan.json: camera.projection: unknown projection 'fisheye' (expected perspective or orthographic)");
    EXPECT_EQ(errorOf(R"({"camera": {"eye": [0, 0, 10], "center": [0, 0, 0], "fov_deg": 20, "ortho_height": 70}})"),
              "plan.json: camera: expected one of 'fov_deg' or 'ortho_height', not both (unless 'projection' is given)");
}

}  // namespace
