// The scalpel-path panel's logic without a window: a path from where the
// blade lies, the entry and target moved through commands with undo, a depth
// drag as one undo step, and the profile computed off the UI thread equal to
// the one computed in place.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "edit/document.h"
#include "edit/scalpel_depth_command.h"
#include "edit/scalpel_path_command.h"
#include "io/scene_file.h"
#include "ui/scalpel_path_editing.h"

using namespace dovetail;

namespace {

// A blade lying along world -y from its tip at (10, 20, 30): its +x (the
// handle) points along +y; a 24 mm sphere of vessel ahead of it.
Scene bladeScene() {
    return parseSceneText(R"({
      "volumes": [{"name": "vessels", "procedural": {"kind": "sphere", "dims": [24, 24, 24], "spacing": [1, 1, 1],
                   "radius": 6}, "transform": {"translate": [-2, -40, 18]},
                   "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]]}}],
      "meshes": [{"name": "scalpel", "procedural": {"kind": "box", "size": [10, 1, 1]},
                  "transform": [[0, -1, 0, 10], [1, 0, 0, 20], [0, 0, 1, 30], [0, 0, 0, 1]]}],
      "camera": {"eye": [0, 0, 200], "center": [0, 0, 0]}
    })", "blade.json", ".");
}

glm::dvec3 tipOf(const Scene& scene) { return glm::dvec3(scene.meshes[0].transform[3]); }

const PathProfile& waitFor(PathProfileWorker& worker) {
    for (int i = 0; i < 6000 && !worker.profile(); ++i) {
        worker.poll();
        if (!worker.profile()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_NE(worker.profile(), nullptr) << worker.error();
    static const PathProfile none;  // a failure above, not a crash
    return worker.profile() ? *worker.profile() : none;
}

}  // namespace

TEST(ScalpelPathEditing, ANewPathStartsAtTheBladesTipAlongItsAxis) {
    const Scene scene = bladeScene();
    const ScalpelPath path = pathFromBlade(scene.meshes[0], 40.0);
    EXPECT_EQ(path.mesh, scene.meshes[0].id);
    EXPECT_NEAR(glm::length(path.entry - glm::dvec3(10, 20, 30)), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(path.target - glm::dvec3(10, -20, 30)), 0.0, 1e-12);  // 40 mm along -y
    EXPECT_EQ(path.depth, 0.0);
    // Placed, the blade keeps its tip and its axis.
    Document document(scene);
    ASSERT_TRUE(document.execute(EditScalpelPath::set(path)));
    EXPECT_NEAR(glm::length(tipOf(document.scene()) - glm::dvec3(10, 20, 30)), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(glm::dvec3(document.scene().meshes[0].transform[0]) - glm::dvec3(0, 1, 0)), 0.0, 1e-12);
}

TEST(ScalpelPathEditing, EntryAndTargetMoveThroughCommandsAndUndo) {
    Document document(bladeScene());
    const ObjectId scalpel = document.scene().meshes[0].id;
    ScalpelPath path = pathFromBlade(document.scene().meshes[0], 40.0);
    path.depth = 30.0;
    document.execute(EditScalpelPath::set(path));
    // The target moved to 20 mm from the entry: the 30 mm depth is clamped to 20, the tip at the target.
    const ScalpelPath nearer = withTarget(document.scene().scalpelPaths[0], {10, 0, 30});
    EXPECT_EQ(nearer.depth, 20.0);
    ASSERT_TRUE(document.execute(EditScalpelPath::set(nearer)));
    EXPECT_NEAR(glm::length(tipOf(document.scene()) - glm::dvec3(10, 0, 30)), 0.0, 1e-12);
    // The entry moved: the depth kept, measured from the new entry.
    const ScalpelPath higher = withEntry(document.scene().scalpelPaths[0], {10, 0, 70});
    EXPECT_EQ(higher.depth, 20.0);
    ASSERT_TRUE(document.execute(EditScalpelPath::set(higher)));
    EXPECT_NEAR(glm::length(tipOf(document.scene()) - glm::dvec3(10, 0, 50)), 0.0, 1e-12);
    ASSERT_TRUE(document.undo());
    EXPECT_EQ(document.scene().scalpelPaths[0], nearer);
    ASSERT_TRUE(document.undo());
    EXPECT_EQ(document.scene().scalpelPaths[0], path);
    EXPECT_NEAR(glm::length(tipOf(document.scene()) - glm::dvec3(10, -10, 30)), 0.0, 1e-12);

    // A slider drag: many depths, one undo step back to where it started.
    const size_t steps = document.undoCount();
    document.beginGesture();
    for (double depth : {31.0, 33.5, 36.0, 38.25})
        ASSERT_TRUE(document.execute(std::make_unique<SetScalpelDepth>(scalpel, depth)));
    document.endGesture();
    EXPECT_EQ(document.undoCount(), steps + 1);
    EXPECT_NEAR(glm::length(tipOf(document.scene()) - glm::dvec3(10, 20 - 38.25, 30)), 0.0, 1e-12);
    ASSERT_TRUE(document.undo());
    EXPECT_EQ(document.scene().scalpelPaths[0].depth, 30.0);
    EXPECT_NEAR(glm::length(tipOf(document.scene()) - glm::dvec3(10, -10, 30)), 0.0, 1e-12);
}

TEST(ScalpelPathEditing, ProfileOffTheUiThreadEqualsTheOneInPlace) {
    Scene scene = bladeScene();
    ScalpelPath path = pathFromBlade(scene.meshes[0], 60.0);
    path.structure = {scene.volumes[0].id, 0.5};
    path.margin = 3.0;
    path.profileSamples = 24;
    scene.scalpelPaths.push_back(path);
    ClearanceCache cache;
    const PathProfile expected = clearanceProfile(scene, path, cache);
    ASSERT_TRUE(expected.firstDepthUnderMargin.has_value());

    PathProfileWorker worker;
    worker.request(scene, path);
    EXPECT_EQ(worker.profile(), nullptr);
    const PathProfile& computed = waitFor(worker);
    ASSERT_EQ(computed.samples.size(), expected.samples.size());
    for (size_t i = 0; i < computed.samples.size(); ++i)
        EXPECT_EQ(computed.samples[i].distance, expected.samples[i].distance);
    EXPECT_EQ(computed.firstDepthUnderMargin, expected.firstDepthUnderMargin);
    // The depth alone, or the blade's pose, changes no profile: nothing recomputed.
    ScalpelPath deeper = path;
    deeper.depth = 12.0;
    scene.meshes[0].transform = scalpelPose(deeper);
    worker.request(scene, deeper);
    EXPECT_FALSE(worker.computing());
    EXPECT_NE(worker.profile(), nullptr);
    // A new margin does: the old profile is not shown for it.
    ScalpelPath wider = path;
    wider.margin = 5.0;
    worker.request(scene, wider);
    EXPECT_TRUE(worker.computing());
    EXPECT_EQ(worker.profile(), nullptr);
    const PathProfile& widened = waitFor(worker);
    ASSERT_TRUE(widened.firstDepthUnderMargin.has_value());
    EXPECT_LT(*widened.firstDepthUnderMargin, *expected.firstDepthUnderMargin);
}

// Back to a set-up whose profile is held while another computes: once that
// one is in (and has replaced it), the set-up asked for is computed again.
TEST(ScalpelPathEditing, ReturningToAnEarlierSetUpGetsItsProfileBack) {
    Scene scene = bladeScene();
    ScalpelPath path = pathFromBlade(scene.meshes[0], 60.0);
    path.structure = {scene.volumes[0].id, 0.5};
    path.profileSamples = 16;
    PathProfileWorker worker;
    worker.request(scene, path);
    const std::optional<double> first = waitFor(worker).firstDepthUnderMargin;
    ScalpelPath wider = path;
    wider.margin = 6.0;
    worker.request(scene, wider);
    worker.request(scene, path);  // asked back before the wider one is in
    for (int i = 0; i < 6000 && worker.computing(); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        worker.poll();
    }
    EXPECT_FALSE(worker.computing());
    ASSERT_NE(worker.profile(), nullptr) << "the wider profile came in and replaced the one asked for";
    EXPECT_EQ(worker.profile()->firstDepthUnderMargin, first);
}
