// Every command type: apply, revert, inverse, merge, no-op, check, its change
// report and its JSON form read back through the registry.
#include <functional>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "edit/command_registry.h"
#include "edit/scene_commands.h"
#include "io/input_error.h"
#include "scene/transform.h"
#include "tests/edit/edit_test_scene.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

using Make = std::function<std::unique_ptr<Command>()>;

struct CommandCase {
    std::string label;
    Make first, second;  // two different values for one property of one object
    Make otherObject;    // the same kind on another object (none for the scene's settings)
    Make badValue;       // a value a scene file cannot hold (none for booleans)
    ChangeReport expected;
};

void PrintTo(const CommandCase& commandCase, std::ostream* out) { *out << commandCase.label; }

ChangeReport objectReport(ObjectId id, Change change) {
    ChangeReport report;
    report.addObject(id, change);
    return report;
}

TransferFunction transferFunction(std::vector<TransferPoint> points, double unitDistance = 1.0) {
    TransferFunction function;
    function.points = std::move(points);
    function.unitDistance = unitDistance;
    return function;
}

std::vector<CommandCase> commandCases() {
    std::vector<CommandCase> cases;
    cases.push_back({"MeshPose",
                     [] { return std::make_unique<SetMeshPose>(kPlate, composeTransform({1, 2, 3}, {10, 20, 30}, {1, 1, 1})); },
                     [] { return std::make_unique<SetMeshPose>(kPlate, composeTransform({4, 5, 6}, {0, 0, 90}, {2, 2, 2})); },
                     [] { return std::make_unique<SetMeshPose>(kScrew, composeTransform({7, 0, 0}, {0, 0, 0}, {1, 1, 1})); },
                     [] { return std::make_unique<SetMeshPose>(kPlate, glm::dmat4(0.0)); },
                     objectReport(kPlate, Change::Placement)});
    cases.push_back({"MeshAppearance",
                     [] { return std::make_unique<SetMeshAppearance>(kPlate, MeshAppearance{{0.2f, 0.4f, 0.6f, 0.8f}, false}); },
                     [] { return std::make_unique<SetMeshAppearance>(kPlate, MeshAppearance{{0.1f, 0.1f, 0.1f, 1.0f}, true}); },
                     [] { return std::make_unique<SetMeshAppearance>(kScrew, MeshAppearance{{0.0f, 1.0f, 0.0f, 0.3f}, true}); },
                     [] { return std::make_unique<SetMeshAppearance>(kPlate, MeshAppearance{{1.5f, 0.0f, 0.0f, 1.0f}, true}); },
                     objectReport(kPlate, Change::Appearance)});
    cases.push_back({"MeshVisibility", [] { return std::make_unique<SetMeshVisibility>(kPlate, false); },
                     [] { return std::make_unique<SetMeshVisibility>(kPlate, true); },
                     [] { return std::make_unique<SetMeshVisibility>(kScrew, false); }, nullptr,
                     objectReport(kPlate, Change::Visibility)});
    cases.push_back({"VolumeTransferFunction",
                     [] {  // a point added
                         return std::make_unique<SetVolumeTransferFunction>(
                             kCt, transferFunction({{0, {0, 0, 0, 0}}, {0.5, {1, 0, 0, 0.25}}, {1, {1, 1, 1, 0.5}}}));
                     },
                     [] {  // points removed, another unit distance
                         return std::make_unique<SetVolumeTransferFunction>(kCt, transferFunction({{0.25, {0, 1, 0, 0.125}}}, 2.0));
                     },
                     [] { return std::make_unique<SetVolumeTransferFunction>(kMr, transferFunction({{3, {1, 1, 1, 1}}})); },
                     [] {  // scalars must increase
                         return std::make_unique<SetVolumeTransferFunction>(kCt, transferFunction({{1, {0, 0, 0, 0}}, {0, {0, 0, 0, 0}}}));
                     },
                     objectReport(kCt, Change::TransferFunction)});
    cases.push_back({"VolumeVisibility", [] { return std::make_unique<SetVolumeVisibility>(kCt, false); },
                     [] { return std::make_unique<SetVolumeVisibility>(kCt, true); },
                     [] { return std::make_unique<SetVolumeVisibility>(kMr, false); }, nullptr,
                     objectReport(kCt, Change::Visibility)});
    cases.push_back({"VolumeOpacityScale", [] { return std::make_unique<SetVolumeOpacityScale>(kCt, 0.5); },
                     [] { return std::make_unique<SetVolumeOpacityScale>(kCt, 2.25); },
                     [] { return std::make_unique<SetVolumeOpacityScale>(kMr, 0.0); },
                     [] { return std::make_unique<SetVolumeOpacityScale>(kCt, -1.0); },
                     objectReport(kCt, Change::Appearance)});
    cases.push_back({"VolumeShading", [] { return std::make_unique<SetVolumeShading>(kCt, VolumeShading{true, 0.3, 0.6, 0.3, 20}); },
                     [] { return std::make_unique<SetVolumeShading>(kCt, VolumeShading{true, 0.1, 0.9, 0.0, 5}); },
                     [] { return std::make_unique<SetVolumeShading>(kMr, VolumeShading{false, 0.3, 0.6, 0.3, 20}); },
                     [] { return std::make_unique<SetVolumeShading>(kCt, VolumeShading{true, 0.3, 0.6, 0.3, 0.5}); },
                     objectReport(kCt, Change::Shading)});
    ChangeReport render;
    render.addRenderSettings();
    cases.push_back({"RenderSettings",
                     [] {
                         RenderSettings settings;
                         settings.slices = 128;
                         settings.intraSlabOrder = IntraSlabOrder::Bsp;
                         return std::make_unique<SetRenderSettings>(settings);
                     },
                     [] {
                         RenderSettings settings;
                         settings.width = 64;
                         settings.adaptiveTolerance = 0.1;
                         return std::make_unique<SetRenderSettings>(settings);
                     },
                     nullptr,
                     [] {
                         RenderSettings settings;
                         settings.slices = 0;
                         return std::make_unique<SetRenderSettings>(settings);
                     },
                     render});
    ChangeReport camera;
    camera.addCamera();
    cases.push_back({"Camera",
                     [] {
                         Camera c;
                         c.eye = {10, 20, 30};
                         c.fovDegrees = 30;
                         return std::make_unique<SetCamera>(c);
                     },
                     [] {
                         Camera c;
                         c.projection = Projection::Orthographic;
                         c.orthoHeight = 80;
                         c.up = {0, 0, 1};
                         c.eye = {0, -100, 0};
                         return std::make_unique<SetCamera>(c);
                     },
                     nullptr,
                     [] {
                         Camera c;
                         c.eye = c.center;
                         return std::make_unique<SetCamera>(c);
                     },
                     camera});
    return cases;
}

class EveryCommand : public ::testing::TestWithParam<CommandCase> {};

TEST_P(EveryCommand, AppliesAndRevertsExactly) {
    const Scene original = editTestScene();
    Scene scene = original;
    auto command = GetParam().first();
    command->check(scene);
    EXPECT_FALSE(command->isNoOp(scene));
    command->apply(scene);
    EXPECT_NE(scene, original);
    EXPECT_TRUE(command->isNoOp(scene));
    const Scene applied = scene;
    command->revert(scene);
    EXPECT_EQ(scene, original);
    command->apply(scene);  // a redo
    EXPECT_EQ(scene, applied);
}

TEST_P(EveryCommand, InverseSetsWhatRevertSets) {
    const Scene original = editTestScene();
    Scene scene = original;
    auto command = GetParam().first();
    command->apply(scene);
    auto inverse = command->inverse();
    EXPECT_STREQ(inverse->kind(), command->kind());
    inverse->apply(scene);
    EXPECT_EQ(scene, original);
}

TEST_P(EveryCommand, MergesTheLaterValueOfTheSameObjectOnly) {
    const Scene original = editTestScene();
    Scene scene = original;
    auto command = GetParam().first();
    command->apply(scene);
    auto later = GetParam().second();
    later->apply(scene);
    const Scene afterBoth = scene;
    ASSERT_TRUE(command->mergeWith(*later));
    command->revert(scene);
    EXPECT_EQ(scene, original);  // back to before the first
    command->apply(scene);
    EXPECT_EQ(scene, afterBoth);  // on to after the second
    if (GetParam().otherObject) {
        EXPECT_FALSE(command->mergeWith(*GetParam().otherObject()));
    }
    // Another kind never merges.
    SetMeshVisibility visibility(kPlate, false);
    SetCamera cameraCommand{Camera{}};
    Command& otherKind = std::string(command->kind()) == "camera" ? static_cast<Command&>(visibility) : cameraCommand;
    EXPECT_FALSE(command->mergeWith(otherKind));
    scene = original;
    command->apply(scene);
    EXPECT_EQ(scene, afterBoth);  // the failed merges changed nothing
}

TEST_P(EveryCommand, ReportsItsObjectAndWhatChanged) {
    ChangeReport report;
    GetParam().first()->reportChanges(report);
    EXPECT_EQ(report, GetParam().expected);
}

TEST_P(EveryCommand, JsonReadsBackToTheSameCommand) {
    const Scene original = editTestScene();
    auto command = GetParam().first();
    nlohmann::json event = command->toJson(original);
    // Through text, as a session file holds it.
    nlohmann::json parsed = nlohmann::json::parse(event.dump());
    auto read = CommandRegistry::standard().fromJson(parsed, original, "events.jsonl: line 1");
    EXPECT_STREQ(read->kind(), command->kind());
    EXPECT_EQ(read->toJson(original), event);
    Scene viaJson = original, direct = original;
    read->apply(viaJson);
    command->apply(direct);
    EXPECT_EQ(viaJson, direct);
}

TEST_P(EveryCommand, CheckRefusesABadValueAndAnUnknownObject) {
    const Scene scene = editTestScene();
    EXPECT_NO_THROW(GetParam().first()->check(scene));
    if (GetParam().badValue) {
        EXPECT_THROW(GetParam().badValue()->check(scene), std::invalid_argument);
    }
    if (GetParam().otherObject) {
        Scene without = scene;
        without.meshes.pop_back();   // the screw
        without.volumes.pop_back();  // mr
        EXPECT_THROW(GetParam().otherObject()->check(without), std::invalid_argument);
        EXPECT_NO_THROW(GetParam().otherObject()->check(scene));
    }
}

INSTANTIATE_TEST_SUITE_P(Commands, EveryCommand, ::testing::ValuesIn(commandCases()),
                         [](const auto& info) { return info.param.label; });

// The event forms of docs/session-format.md, as a session file writes them.
std::unique_ptr<Command> read(const std::string& text, const Scene& scene) {
    return CommandRegistry::standard().fromJson(nlohmann::json::parse(text), scene, "events.jsonl: line 7");
}

std::string errorOf(const std::string& text) {
    try {
        read(text, editTestScene());
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

TEST(CommandJson, TransformIsRowMajor) {
    const Scene scene = editTestScene();
    // Row-major: the translation is the last number of each of the first three rows.
    auto command = read(R"({"mesh": "plate", "transform": [1, 0, 0, 10, 0, 1, 0, 20, 0, 0, 1, 30, 0, 0, 0, 1]})", scene);
    Scene edited = scene;
    command->apply(edited);
    glm::dvec4 origin = edited.meshes[0].transform * glm::dvec4(0, 0, 0, 1);
    EXPECT_EQ(origin, glm::dvec4(10, 20, 30, 1));
    nlohmann::json written = command->toJson(edited);
    EXPECT_EQ(written["transform"][3], 10.0);
    EXPECT_EQ(written["transform"][7], 20.0);
    EXPECT_EQ(written["transform"][11], 30.0);
    EXPECT_EQ(written["mesh"], "plate");
}

TEST(CommandJson, ReadsEveryEventOfTheSessionFormat) {
    Scene scene = editTestScene();
    const char* events[] = {
        R"({"mesh": "plate", "color": [0.5, 0.5, 0.5, 0.25]})",
        R"({"mesh": "screw", "visible": false})",
        R"({"mesh": "plate", "lit": false})",
        R"({"volume": "ct", "transfer_function": {"points": [[0, 0, 0, 0, 0], [2, 1, 0, 0, 0.75]], "unit_distance": 3}})",
        R"({"volume": "mr", "visible": false})",
        R"({"volume": "ct", "opacity_scale": 0.5})",
        R"({"volume": "ct", "shading": {"diffuse": 0.9, "shininess": 40}})",
        R"({"render": {"slices": 128}})",
        R"({"camera": {"eye": [1, 2, 3], "center": [0, 0, 0], "up": [0, 0, 1], "fov_deg": 30}})",
    };
    for (const char* event : events) read(event, scene)->apply(scene);
    const Mesh& plate = scene.meshes[0];
    EXPECT_EQ(plate.color, glm::vec4(0.5f, 0.5f, 0.5f, 0.25f));
    EXPECT_FALSE(plate.lit);  // "lit" alone keeps the colour just set
    EXPECT_FALSE(scene.meshes[1].visible);
    EXPECT_EQ(scene.volumes[0].transfer.points.size(), 2u);
    EXPECT_EQ(scene.volumes[0].transfer.points[1].rgba, glm::dvec4(1, 0, 0, 0.75));
    EXPECT_EQ(scene.volumes[0].transfer.unitDistance, 3.0);
    EXPECT_FALSE(scene.volumes[1].visible);
    EXPECT_EQ(scene.volumes[0].opacityScale, 0.5);
    // The object given turns shading on; keys left out keep the volume's values.
    EXPECT_EQ(scene.volumes[0].shading, (VolumeShading{true, 0.3, 0.9, 0.3, 40.0}));
    EXPECT_EQ(scene.render.slices, 128);
    EXPECT_EQ(scene.render.width, RenderSettings().width);  // keys left out keep their values
    EXPECT_EQ(scene.camera.eye, glm::dvec3(1, 2, 3));
    EXPECT_EQ(scene.camera.up, glm::dvec3(0, 0, 1));
    EXPECT_EQ(scene.camera.fovDegrees, 30.0);
}

// Shading set, undone and written as its event: every key, read back as itself.
TEST(CommandJson, ShadingIsAnUndoableCommandWithItsChangeFlag) {
    Scene scene = editTestScene();
    VolumeShading shading{true, 0.1, 0.8, 0.4, 12.0};
    SetVolumeShading command(scene.volumes[0].id, shading);
    command.check(scene);
    command.apply(scene);
    EXPECT_EQ(scene.volumes[0].shading, shading);
    ChangeReport report;
    command.reportChanges(report);
    EXPECT_EQ(report.object(scene.volumes[0].id), Change::Shading);
    EXPECT_EQ(read(command.toJson(scene).dump(), scene)->name(scene), command.name(scene));
    command.inverse()->apply(scene);
    EXPECT_EQ(scene.volumes[0].shading, VolumeShading{});
    EXPECT_EQ(errorOf(R"({"volume": "ct", "shading": {"specular": 11}})"),
              "events.jsonl: line 7: shading.specular: expected a number from 0 to 10");
}

TEST(CommandJson, PartialRenderSettingsKeepTheScenesOthers) {
    Scene scene = editTestScene();
    scene.render.width = 77;
    auto command = read(R"({"render": {"msaa": 4}})", scene);
    command->apply(scene);
    EXPECT_EQ(scene.render.msaa, 4);
    EXPECT_EQ(scene.render.width, 77);
}

TEST(CommandJson, ErrorsNameTheSourceAndTheKey) {
    EXPECT_EQ(errorOf(R"({"mesh": "nail", "visible": true})"),
              "events.jsonl: line 7: mesh: no mesh named 'nail' (the scene has 'plate', 'screw')");
    EXPECT_EQ(errorOf(R"({"mesh": "plate", "transform": [1, 0, 0]})"),
              "events.jsonl: line 7: transform: expected a 4x4 row-major matrix (16 numbers or 4 rows of 4)");
    EXPECT_EQ(errorOf(R"({"mesh": "plate", "color": [1, 0, 0, 2]})"),
              "events.jsonl: line 7: color[3]: expected a number from 0 to 1");
    EXPECT_EQ(errorOf(R"({"volume": "ct", "opacity_scale": -0.5})"),
              "events.jsonl: line 7: opacity_scale: expected a number of at least 0");
    EXPECT_EQ(errorOf(R"({"mesh": "plate", "transform": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "visible": true})"),
              "events.jsonl: line 7: visible: 'transform' and 'visible' are changes of two commands: one change per event");
    EXPECT_EQ(errorOf(R"({"mesh": "plate", "opacity_scale": 1})"),
              "events.jsonl: line 7: opacity_scale: unknown key (expected one of: 'transform', 'color', 'lit', 'visible', "
              "'registration')");
    EXPECT_EQ(errorOf(R"({"transform": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]})"),
              "events.jsonl: line 7: transform: unknown key (expected one of: 'render', 'camera', 'clearances', 'landmarks', "
              "'measurements', 'scalpel_paths', or an object: 'landmark', 'measurement', 'mesh', 'scalpel', 'scalpel_path', "
              "'volume')");
    EXPECT_EQ(errorOf(R"({"mesh": "plate"})"),
              "events.jsonl: line 7: (top level): expected a change: one of 'transform', 'color', 'lit', 'visible', "
              "'registration'");
    EXPECT_EQ(errorOf(R"({"mesh": "plate", "volume": "ct", "visible": true})"),
              "events.jsonl: line 7: (top level): expected one of 'mesh' and 'volume', not both");
    EXPECT_EQ(errorOf(R"([1, 2])"), "events.jsonl: line 7: (top level): expected an object (one change)");
    EXPECT_EQ(errorOf(R"({"camera": {"eye": [0, 0, 0], "center": [0, 0, 0]}})"),
              "events.jsonl: line 7: camera.center: equals the eye");
}

TEST(CommandJson, ANameTwoObjectsShareCannotBeRead) {
    Scene scene = editTestScene();
    scene.meshes[1].name = "plate";
    try {
        read(R"({"mesh": "plate", "visible": false})", scene);
        FAIL() << "read an ambiguous name";
    } catch (const InputError& error) {
        EXPECT_STREQ(error.what(), "events.jsonl: line 7: mesh: 2 meshes are named 'plate': names must be unique to be recorded");
    }
}

TEST(CommandNames, SayWhatAndWhichObject) {
    const Scene scene = editTestScene();
    EXPECT_EQ(SetMeshPose(kPlate, glm::dmat4(1.0)).name(scene), "Move 'plate'");
    EXPECT_EQ(SetMeshVisibility(kScrew, false).name(scene), "Hide 'screw'");
    EXPECT_EQ(SetVolumeVisibility(kMr, true).name(scene), "Show 'mr'");
    EXPECT_EQ(SetVolumeTransferFunction(kCt, TransferFunction{}).name(scene), "Transfer function of 'ct'");
    EXPECT_EQ(SetCamera(Camera{}).name(scene), "Camera");
}

TEST(CommandRegistry, RefusesAKeyTakenTwice) {
    CommandRegistry registry;
    addSceneCommands(registry);
    EXPECT_THROW(addPropertyCommand<MeshVisibilityProperty>(registry), std::invalid_argument);
}

}  // namespace
