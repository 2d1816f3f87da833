// The view's clearances (planning/clearance_view.h): per-vertex bands of a
// sphere above a box volume's face against the closed form, and their update
// when a command moves the mesh through the Document.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "edit/document.h"
#include "edit/scene_commands.h"
#include "planning/clearance_view.h"
#include "tests/planning/planning_test_scenes.h"

using namespace dovetail;

namespace {

// A binary box of 1 mm voxels, indices (2, 2, 0) to (37, 37, 9): its top face
// (the 0.5 surface, half a voxel above the top centres) is the plane of
// index z = 9.5, world z = 10 (voxel centres at (i + 0.5) mm), from x, y = 2
// to 38. A sphere of radius 6 centred above the face's middle at `gap` mm
// from it: every vertex lies above the face, so its distance to the
// structure is its height above the plane, z - 10.
constexpr double kFace = 10.0, kRadius = 6.0;
const double kHalfDiagonal = 0.5 * std::sqrt(3.0);  // the volume's bound (planning/clearance.h)

Scene boxAndSphere(double gap) {
    Scene scene;
    scene.volumes.push_back(boxVolume({40, 40, 30}, glm::dvec3(1.0), {2, 2, 0}, {37, 37, 9}));
    scene.meshes.push_back(
        sphereMesh(kRadius, glm::translate(glm::dmat4(1.0), {20.0, 20.0, kFace + gap + kRadius}), 24, 12));
    Mesh other = sphereMesh(2.0, glm::translate(glm::dmat4(1.0), {60.0, 0.0, 0.0}), 8, 4);
    other.id = 3;
    other.name = "elsewhere";
    scene.meshes.push_back(other);
    ClearanceSetup setup;
    setup.mesh = 2;
    setup.structure = {1, 0.5};
    scene.clearances.push_back(setup);
    return scene;
}

size_t reds(const ClearanceView& view) { return view.shown().at(0).report.result.bandCounts[0]; }

}  // namespace

// Each position's value is its height above the face within the volume's
// bound [true, true + half the voxel diagonal], and its colour is the band of
// that height wherever the bound cannot straddle a band limit.
TEST(ClearanceView, SphereVerticesTakeTheBandOfTheirHeightAboveTheBox) {
    Scene scene = boxAndSphere(1.0);
    ASSERT_NEAR(apply(scene.volumes[0].indexToWorld(), {19.5, 19.5, 9.5}).z, kFace, 1e-12);
    ClearanceView view;
    ASSERT_TRUE(view.update(scene));
    ASSERT_EQ(view.shown().size(), 1u);
    ASSERT_TRUE(view.shown()[0].error.empty()) << view.shown()[0].error;
    const Mesh& sphere = scene.meshes[0];
    ASSERT_EQ(view.vertexBands().count(sphere.id), 1u);
    ASSERT_EQ(view.vertexBands().count(3), 0u);  // not measured: its own colour
    const VertexBands& bands = view.vertexBands().at(sphere.id);
    ASSERT_EQ(bands.values.size(), sphere.positions.size());
    int checked[3] = {0, 0, 0};
    for (size_t i = 0; i < sphere.positions.size(); ++i) {
        const double height = apply(sphere.transform, sphere.positions[i]).z - kFace;
        EXPECT_GE(bands.values[i], height - 1e-4) << "position " << i;  // float values
        EXPECT_LE(bands.values[i], height + kHalfDiagonal + 1e-4) << "position " << i;
        const double limits[2] = {bands.bands.redBelow, bands.bands.amberBelow};
        bool clear = true;
        for (double limit : limits) clear = clear && (height + kHalfDiagonal < limit || height >= limit);
        if (!clear) continue;
        const int expected = height < limits[0] ? 0 : height < limits[1] ? 1 : 2;
        const glm::vec3 colors[3] = {bands.colors.red, bands.colors.amber, bands.colors.green};
        EXPECT_EQ(bandColor(bands, bands.values[i]), colors[expected]) << "position " << i << ", height " << height;
        ++checked[expected];
    }
    // Heights 1 to 13 mm: every band is checked at some vertices.
    EXPECT_GT(checked[0], 0);
    EXPECT_GT(checked[1], 0);
    EXPECT_GT(checked[2], 0);
    // The minimum: the south pole, 1 mm above the face; its line ends on the face.
    const ClearanceResult& result = view.shown()[0].report.result;
    EXPECT_GE(result.minimum, 1.0 - 1e-9);
    EXPECT_LE(result.minimum, 1.0 + kHalfDiagonal);
    EXPECT_NEAR(result.meshPoint.z, kFace + 1.0, 1e-9);
    EXPECT_NEAR(result.structurePoint.z, kFace, kHalfDiagonal);
}

// A pose command through the Document lowers the sphere by 2 mm: the next
// update computes its clearance again, the minimum falls by 2 mm (each within
// the bound) and vertices turn red. Moving a mesh no set-up measures computes
// nothing.
TEST(ClearanceView, MovingTheMeshByACommandChangesItsBands) {
    Document document(boxAndSphere(3.0));
    ClearanceView view;
    ASSERT_TRUE(view.update(document.scene()));
    EXPECT_FALSE(view.update(document.scene()));  // nothing moved
    const double before = view.shown()[0].report.result.minimum;
    const size_t redBefore = reds(view);
    const std::vector<float> valuesBefore = view.vertexBands().at(2).values;
    EXPECT_EQ(redBefore, 0u);  // 3 mm and more above the face: amber at least

    document.execute(std::make_unique<SetMeshPose>(3, glm::translate(glm::dmat4(1.0), {70.0, 0.0, 0.0})));
    EXPECT_FALSE(view.update(document.scene()));

    glm::dmat4 lowered = document.scene().meshes[0].transform;
    lowered[3].z -= 2.0;
    document.execute(std::make_unique<SetMeshPose>(2, lowered));
    ASSERT_TRUE(view.update(document.scene()));
    const double after = view.shown()[0].report.result.minimum;
    EXPECT_NEAR(after, before - 2.0, kHalfDiagonal);
    EXPECT_GE(after, 1.0 - 1e-9);
    EXPECT_GT(reds(view), redBefore);
    const std::vector<float>& valuesAfter = view.vertexBands().at(2).values;
    for (size_t i = 0; i < valuesAfter.size(); ++i) EXPECT_NEAR(valuesAfter[i], valuesBefore[i] - 2.0, kHalfDiagonal);

    // Undone: the first result again, exactly (same inputs, same cache).
    document.undo();
    ASSERT_TRUE(view.update(document.scene()));
    EXPECT_EQ(view.shown()[0].report.result.minimum, before);
    EXPECT_EQ(view.vertexBands().at(2).values, valuesBefore);
}

// A set-up naming a mesh the scene lacks is an error of that row, not a throw.
TEST(ClearanceView, AMissingObjectIsReportedOnItsRow) {
    Scene scene = boxAndSphere(1.0);
    scene.clearances[0].structure.object = 99;
    ClearanceView view;
    view.update(scene);
    ASSERT_EQ(view.shown().size(), 1u);
    EXPECT_NE(view.shown()[0].error.find("99"), std::string::npos) << view.shown()[0].error;
    EXPECT_TRUE(view.vertexBands().empty());
}

// Built off the calling thread, the distance transform leaves the set-up
// pending (no colouring) until an update finds it done; then the result is
// the one a synchronous build gives, exactly.
TEST(ClearanceView, ADistanceTransformBuiltInTheBackgroundGivesTheSameResult) {
    Scene scene = boxAndSphere(1.0);
    ClearanceView synchronous;
    synchronous.update(scene);
    ClearanceView background;
    background.background(true);
    background.update(scene);
    ASSERT_EQ(background.shown().size(), 1u);
    EXPECT_TRUE(background.shown()[0].pending);
    EXPECT_TRUE(background.vertexBands().empty());
    EXPECT_TRUE(background.pending());
    bool recoloured = false;
    for (int i = 0; i < 2000 && background.shown()[0].pending; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        recoloured = background.update(scene);
    }
    ASSERT_FALSE(background.shown()[0].pending);
    EXPECT_FALSE(background.pending());
    EXPECT_TRUE(recoloured);
    EXPECT_GT(background.lastFieldMs(), 0.0);
    EXPECT_EQ(background.shown()[0].report.result.minimum, synchronous.shown()[0].report.result.minimum);
    EXPECT_EQ(background.vertexBands(), synchronous.vertexBands());
}

// A sheared volume cannot be measured: built in the background, the error
// reaches the set-up's row as it does synchronously.
TEST(ClearanceView, ABackgroundBuildsErrorReachesTheRow) {
    Scene scene = boxAndSphere(1.0);
    scene.volumes[0].transform[1][0] = 0.5;  // y's axis leans into x: not orthogonal
    ClearanceView background;
    background.background(true);
    background.update(scene);
    for (int i = 0; i < 2000 && background.shown()[0].pending; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        background.update(scene);
    }
    ASSERT_EQ(background.shown().size(), 1u);
    EXPECT_FALSE(background.shown()[0].pending);
    EXPECT_NE(background.shown()[0].error.find("orthogonal"), std::string::npos) << background.shown()[0].error;
}
