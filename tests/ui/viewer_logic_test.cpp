// The window's logic without a window: the title, saving the document, and
// loading a scene off the UI thread.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "edit/scene_commands.h"
#include "io/scene_file.h"
#include "ui/plan_saving.h"
#include "ui/scene_loading.h"

namespace dovetail {
namespace {

const char* const kScene = R"({
  "meshes": [{"name": "plate", "procedural": {"kind": "box", "size": [4, 3, 1]}}],
  "camera": {"eye": [0, 0, 50], "center": [0, 0, 0]}})";

std::filesystem::path folder() {
    auto path = std::filesystem::temp_directory_path() / ("dovetail-viewer-logic-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    return path;
}

std::optional<LoadedScene> waitFor(SceneLoading& loading) {
    for (int i = 0; i < 600; ++i) {
        if (auto loaded = loading.take()) return loaded;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return std::nullopt;
}

TEST(ViewerLogic, TitleNamesTheFileAndMarksUnsavedEdits) {
    EXPECT_EQ(windowTitle("plans/skull.json", false), "Dovetail - plans/skull.json");
    EXPECT_EQ(windowTitle("plans/skull.json", true), "Dovetail - plans/skull.json*");
}

TEST(ViewerLogic, SavingWritesThePlanAndMarksTheDocumentSaved) {
    const std::string path = (folder() / "plan.json").string();
    std::ofstream(path) << kScene;
    Document document(loadSceneFile(path));
    glm::dmat4 moved(1.0);
    moved[3] = glm::dvec4(1.25, -2.5, 3.0, 1.0);
    document.execute(std::make_unique<SetMeshPose>(document.scene().meshes[0].id, moved));
    ASSERT_TRUE(document.isModified());
    EXPECT_EQ(saveDocument(document, path), "");
    EXPECT_FALSE(document.isModified());
    EXPECT_EQ(loadSceneFile(path).meshes[0].transform, moved);
    // A folder that does not exist: the error names the file; still modified after a new edit.
    moved[3].x = 9.0;
    document.execute(std::make_unique<SetMeshPose>(document.scene().meshes[0].id, moved));
    std::string error = saveDocument(document, (folder() / "missing" / "plan.json").string());
    EXPECT_NE(error.find("plan.json"), std::string::npos) << error;
    EXPECT_TRUE(document.isModified());
    std::filesystem::remove_all(folder());
}

TEST(ViewerLogic, LoadingRunsOffTheCallersThreadAndReportsErrors) {
    const std::string path = (folder() / "scene.json").string();
    std::ofstream(path) << kScene;
    SceneLoading loading;
    loading.start(path);
    std::optional<LoadedScene> loaded = waitFor(loading);
    ASSERT_TRUE(loaded);
    EXPECT_FALSE(loading.running());
    EXPECT_EQ(loaded->error, "");
    EXPECT_EQ(loaded->scene.meshes.size(), 1u);
    std::ofstream(path) << R"({"meshes": [{"name": "plate", "procedural": {"kind": "teapot"}}]})";
    loading.start(path);
    loaded = waitFor(loading);
    ASSERT_TRUE(loaded);
    EXPECT_NE(loaded->error.find("scene.json"), std::string::npos) << loaded->error;
    EXPECT_NE(loaded->error.find("kind"), std::string::npos) << loaded->error;
    std::filesystem::remove_all(folder());
}

}  // namespace
}  // namespace dovetail
