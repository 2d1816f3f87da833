// The scalpel's depth along its path: one undoable edit that moves the mesh
// with it, its JSON form read back to the same command, the plan keeping the
// path and clearance set-ups.
#include <filesystem>

#include <gtest/gtest.h>

#include "edit/command_registry.h"
#include "edit/document.h"
#include "edit/scalpel_depth_command.h"
#include "io/input_error.h"
#include "io/plan_file.h"
#include "io/scene_file.h"
#include "planning/scalpel_path.h"

using namespace dovetail;

namespace {

Scene pathScene() {
    return parseSceneText(R"({
      "volumes": [{"name": "vessels", "procedural": {"kind": "sphere", "dims": [8, 8, 8]},
                   "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]]}}],
      "meshes": [{"name": "scalpel", "procedural": {"kind": "box", "size": [10, 1, 1]}},
                 {"name": "plate", "procedural": {"kind": "box", "size": [4, 3, 1]}}],
      "camera": {"eye": [0, 0, 50], "center": [0, 0, 0]},
      "clearances": [{"mesh": "plate", "volume": "vessels", "threshold": 0.5,
                      "bands": {"red_below": 1, "amber_below": 3}},
                     {"mesh": "plate", "to_mesh": "scalpel"}],
      "scalpel_paths": [{"mesh": "scalpel", "entry": [0, 0, 30], "target": [0, 0, -10], "depth": 5,
                         "margin": 1.5, "volume": "vessels", "threshold": 0.5, "profile_samples": 16}]
    })", "path.json", ".");
}

}  // namespace

TEST(ScalpelDepth, ReadsTheSetUpsOfAScene) {
    Scene scene = pathScene();
    ASSERT_EQ(scene.clearances.size(), 2u);
    EXPECT_EQ(scene.clearances[0].mesh, scene.meshes[1].id);
    EXPECT_EQ(scene.clearances[0].structure.object, scene.volumes[0].id);
    EXPECT_EQ(scene.clearances[0].structure.threshold, 0.5);
    EXPECT_EQ(scene.clearances[0].bands, (ClearanceBands{1.0, 3.0}));
    EXPECT_FALSE(scene.clearances[1].structure.isVolume());
    ASSERT_EQ(scene.scalpelPaths.size(), 1u);
    EXPECT_EQ(scene.scalpelPaths[0].depth, 5.0);
    EXPECT_EQ(scene.scalpelPaths[0].profileSamples, 16);
}

TEST(ScalpelDepth, OneUndoableEditSetsTheDepthAndThePose) {
    Document document(pathScene());
    ObjectId scalpel = document.scene().meshes[0].id;
    glm::dmat4 before = document.scene().meshes[0].transform;
    ASSERT_TRUE(document.execute(std::make_unique<SetScalpelDepth>(scalpel, 12.5)));
    EXPECT_EQ(document.scene().scalpelPaths[0].depth, 12.5);
    // The tip (the mesh's origin) 12.5 mm from the entry toward the target.
    glm::dvec4 tip = document.scene().meshes[0].transform * glm::dvec4(0, 0, 0, 1);
    EXPECT_NEAR(glm::length(glm::dvec3(tip) - glm::dvec3(0, 0, 30 - 12.5)), 0.0, 1e-12);
    EXPECT_EQ(document.scene().meshes[0].transform, scalpelPose(document.scene().scalpelPaths[0]));
    EXPECT_EQ(document.undoName(), "Advance 'scalpel'");
    EXPECT_TRUE(contains(document.changes().object(scalpel), Change::Placement));
    ASSERT_TRUE(document.undo());
    EXPECT_EQ(document.scene().scalpelPaths[0].depth, 5.0);
    EXPECT_EQ(document.scene().meshes[0].transform, before);  // the pose as it was, not the path's at 5
    EXPECT_FALSE(document.isModified());
}

TEST(ScalpelDepth, ItsJsonFormReadsBackAndBadDepthsAreRefused) {
    Scene scene = pathScene();
    ObjectId scalpel = scene.meshes[0].id;
    SetScalpelDepth command(scalpel, 20.0);
    nlohmann::json event = command.toJson(scene);
    EXPECT_EQ(event, nlohmann::json::parse(R"({"scalpel": "scalpel", "depth": 20.0})"));
    std::unique_ptr<Command> read = CommandRegistry::standard().fromJson(event, scene, "s.jsonl: line 2");
    auto* depth = dynamic_cast<SetScalpelDepth*>(read.get());
    ASSERT_NE(depth, nullptr);
    EXPECT_EQ(depth->depth(), 20.0);
    // The undo's event (depth and the pose before) reads back too.
    Scene applied = scene;
    command.apply(applied);
    nlohmann::json undo = command.inverse()->toJson(applied);
    std::unique_ptr<Command> reverse = CommandRegistry::standard().fromJson(undo, applied, "s.jsonl: line 3");
    reverse->apply(applied);
    EXPECT_EQ(applied, scene);
    try {
        CommandRegistry::standard().fromJson(nlohmann::json::parse(R"({"scalpel": "scalpel", "depth": 41})"), scene,
                                             "s.jsonl: line 4");
        FAIL() << "a depth past the target was read";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("s.jsonl: line 4: depth: expected a depth from 0 to the path's length"),
                  std::string::npos)
            << error.what();
    }
    EXPECT_THROW(CommandRegistry::standard().fromJson(nlohmann::json::parse(R"({"scalpel": "plate", "depth": 1})"),
                                                      scene, "s.jsonl: line 5"),
                 InputError);
}

TEST(ScalpelDepth, ThePlanKeepsPathsAndClearances) {
    Scene scene = pathScene();
    Document document(scene);
    document.execute(std::make_unique<SetScalpelDepth>(scene.meshes[0].id, 7.25));
    std::string text = planText(document.scene(), std::filesystem::current_path().string(), "plan.json");
    Scene reread = parseSceneText(text, "plan.json", std::filesystem::current_path().string());
    EXPECT_EQ(reread.clearances, document.scene().clearances);
    EXPECT_EQ(reread.scalpelPaths, document.scene().scalpelPaths);
    EXPECT_EQ(reread.meshes[0].transform, document.scene().meshes[0].transform);
}

TEST(ScalpelDepth, BadSetUpsNameTheirJsonPath) {
    auto error = [](const std::string& setups) {
        try {
            parseSceneText(R"({"meshes": [{"name": "scalpel", "procedural": {"kind": "box"}}],
                               "camera": {"eye": [0, 0, 50], "center": [0, 0, 0]}, )" + setups + "}",
                           "bad.json", ".");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(error(R"("clearances": [{"mesh": "knife", "to_mesh": "scalpel"}])")
                  .find("bad.json: clearances[0].mesh: no mesh named 'knife'"),
              std::string::npos);
    EXPECT_NE(error(R"("scalpel_paths": [{"mesh": "scalpel", "entry": [0, 0, 1], "target": [0, 0, 1]}])")
                  .find("bad.json: scalpel_paths[0].target: equals the entry"),
              std::string::npos);
    EXPECT_NE(error(R"("clearances": [{"mesh": "scalpel", "to_mesh": "scalpel", "threshold": 1}])")
                  .find("bad.json: clearances[0].threshold: only a 'volume' has a threshold"),
              std::string::npos);
    // A mesh is the blade of one path: the edits name a path by its blade.
    const std::string twice = error(R"("scalpel_paths": [{"mesh": "scalpel", "entry": [0, 0, 1], "target": [0, 0, 0]},
                                                          {"mesh": "scalpel", "entry": [0, 0, 2], "target": [0, 0, 0]}])");
    EXPECT_NE(twice.find("bad.json: scalpel_paths[1].mesh: this mesh already has a path"), std::string::npos) << twice;
}
