// SlabRenderer::update: a renderer kept up to date edit by edit (Document
// commands, then update with the Document's report) draws the same bytes as
// a fresh renderer given the edited scene, after every edit.
#include <cstring>
#include <memory>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "edit/document.h"
#include "edit/scene_commands.h"
#include "render/slab_renderer.h"
#include "scene/procedural.h"
#include "scene/sample_meshes.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

Scene startingScene() {
    Scene scene = headOnScene(24, 32, false);
    scene.background = glm::dvec3(0.1);
    scene.render.attenuationCorrection = true;
    scene.volumes.push_back(gelBox(glm::dvec3(0.3, 0.5, 0.9), 0.02));
    Volume second = gelBox(glm::dvec3(0.9, 0.2, 0.1), 0.05);
    second.transform = glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(20.0, 10.0, 30.0)), glm::dvec3(0.5));
    scene.volumes.push_back(second);
    scene.meshes.push_back(flatSquare(32.1, 40.0, glm::vec4(1.0f, 0.6f, 0.1f, 0.5f)));
    scene.meshes.push_back(flatSquare(10.0, 30.0, glm::vec4(0.2f, 0.9f, 0.4f, 1.0f)));
    return scene;
}

// The liquid of the sample scenes standing in the gel, `segments` around.
Mesh liquidAt(double level, int segments) {
    Mesh liquid = containerLiquid(20.0, level, segments);
    liquid.transform = glm::translate(glm::dmat4(1.0), glm::dvec3(32.0, 32.0, 4.0));
    liquid.color = glm::vec4(0.9f, 0.2f, 0.3f, 0.6f);
    return liquid;
}

// Three translucent meshes of different triangle counts inside the gel, each
// with an id (what the change report names).
Scene threeMeshScene() {
    Scene scene = headOnScene(32, 24, false);
    scene.volumes.push_back(gelBox(glm::dvec3(0.3, 0.5, 0.9), 0.02));
    scene.volumes[0].id = 1;
    scene.meshes.push_back(flatSquare(20.0, 40.0, glm::vec4(1.0f, 0.6f, 0.1f, 0.5f)));
    scene.meshes.push_back(liquidAt(45.0, 24));
    Mesh glass = glassContainer(30.0, 60.0, 2.0, 20);
    glass.transform = glm::translate(glm::dmat4(1.0), glm::dvec3(32.0, 32.0, 2.0));
    glass.color = glm::vec4(0.8f, 0.9f, 1.0f, 0.3f);
    scene.meshes.push_back(glass);
    for (size_t m = 0; m < scene.meshes.size(); ++m) scene.meshes[m].id = ObjectId(11 + m);
    return scene;
}

}  // namespace

TEST(IncrementalUpdate, EveryEditDrawsAsAFreshRendererOfTheEditedScene) {
    render(startingScene());  // makes the shared context current
    Document document(startingScene());
    const ObjectId square = document.scene().meshes[0].id, opaque = document.scene().meshes[1].id;
    const ObjectId gel = document.scene().volumes[0].id, second = document.scene().volumes[1].id;
    SlabRenderer renderer;
    renderer.setScene(document.scene());
    renderer.render(document.scene());

    TransferFunction warmer = document.scene().volumes[0].transfer;
    warmer.points[1].rgba = glm::dvec4(0.9, 0.4, 0.1, 0.04);
    TransferFunction morePoints = warmer;
    morePoints.points.insert(morePoints.points.begin() + 1, TransferPoint{0.5, glm::dvec4(0.2, 0.9, 0.2, 0.01)});
    Camera aside = document.scene().camera;
    aside.eye += glm::dvec3(15.0, -5.0, 0.0);
    RenderSettings fewerSlices = document.scene().render;
    fewerSlices.slices = 20;
    fewerSlices.intraSlabOrder = IntraSlabOrder::Bsp;

    std::pair<std::string, std::unique_ptr<Command>> edits[] = {
        {"move the square", std::make_unique<SetMeshPose>(square, glm::rotate(document.scene().meshes[0].transform,
                                                                               0.4, glm::dvec3(0.0, 1.0, 0.0)))},
        {"make the opaque mesh translucent",
         std::make_unique<SetMeshAppearance>(opaque, MeshAppearance{glm::vec4(0.2f, 0.9f, 0.4f, 0.6f), true})},
        {"hide the square", std::make_unique<SetMeshVisibility>(square, false)},
        {"warmer transfer function", std::make_unique<SetVolumeTransferFunction>(gel, warmer)},
        {"a transfer point more", std::make_unique<SetVolumeTransferFunction>(gel, morePoints)},
        {"hide the second gel", std::make_unique<SetVolumeVisibility>(second, false)},
        {"halve the gel's opacity", std::make_unique<SetVolumeOpacityScale>(gel, 0.5)},
        {"move the camera", std::make_unique<SetCamera>(aside)},
        {"fewer slices, bsp order", std::make_unique<SetRenderSettings>(fewerSlices)},
        {"show the square", std::make_unique<SetMeshVisibility>(square, true)},
        {"one transfer point fewer again", std::make_unique<SetVolumeTransferFunction>(gel, warmer)},
    };
    auto check = [&](const std::string& step) {
        renderer.update(document.scene(), document.changes());
        document.clearChanges();
        renderer.render(document.scene());
        Image kept, fresh = render(document.scene());
        renderer.readImage(kept);
        EXPECT_TRUE(sameBytes(kept, fresh)) << "after: " << step;
    };
    Image first;
    renderer.readImage(first);
    for (auto& [step, command] : edits) {
        ASSERT_TRUE(document.execute(std::move(command))) << step;
        check(step);
    }
    ASSERT_TRUE(document.undo());
    check("undo");
    // The edits reached the image (else equality proves nothing).
    Image last;
    renderer.readImage(last);
    EXPECT_FALSE(sameBytes(first, last));
}

// Issue 10, item 2: "a changed mesh re-uploads that mesh". Mesh 2 of 3 is
// given new triangles (more, as many, fewer); its edit uploads its own
// triangles and no other mesh's, and the image is a fresh renderer's.
TEST(IncrementalUpdate, AChangedMeshUploadsOnlyItsOwnTriangles) {
    Scene scene = threeMeshScene();
    render(scene);  // makes the shared context current
    SlabRenderer renderer;
    renderer.setScene(scene);
    renderer.render(scene);
    Image first;
    renderer.readImage(first);

    struct Edit {
        std::string name;
        std::vector<size_t> meshes;  // which meshes get new triangles
        double level;
        int segments;
    } edits[] = {
        {"more triangles", {1}, 45.0, 36},
        {"as many, lower", {1}, 30.0, 36},
        {"fewer", {1}, 40.0, 12},
        {"the first and the last at once", {0, 2}, 0.0, 0},
        {"bsp order, more again", {1}, 50.0, 28},
    };
    for (const Edit& edit : edits) {
        if (edit.name.rfind("bsp", 0) == 0) {
            scene.render.intraSlabOrder = IntraSlabOrder::Bsp;
            renderer.render(scene);
        }
        ChangeReport changes;
        size_t expected = 0;
        for (size_t m : edit.meshes) {
            Mesh& mesh = scene.meshes[m];
            const ObjectId id = mesh.id;
            const glm::dmat4 transform = mesh.transform;
            const glm::vec4 color = mesh.color;
            if (m == 1) mesh = liquidAt(edit.level, edit.segments);
            else if (m == 0) mesh = flatSquare(24.0, 30.0, color);
            else mesh = glassContainer(28.0, 58.0, 2.0, 16);
            mesh.id = id;
            mesh.color = color;
            if (m != 0) mesh.transform = transform;
            changes.addObject(id, Change::Geometry);
            expected += mesh.triangleCount();
        }
        const uint64_t before = renderer.meshBuffers().trianglesUploaded();
        renderer.update(scene, changes);
        // Only what update sent (a frame may upload the bsp pieces after it).
        EXPECT_EQ(renderer.meshBuffers().trianglesUploaded() - before, expected) << edit.name;
        renderer.render(scene);
        Image kept, fresh = render(scene);
        renderer.readImage(kept);
        EXPECT_TRUE(sameBytes(kept, fresh)) << "after: " << edit.name;
    }
    Image last;
    renderer.readImage(last);
    EXPECT_FALSE(sameBytes(first, last));  // the edits reached the image
}

// A changed mesh in the bsp order: its tree is built again, the other
// meshes' are kept (three balls apart: a tree each), and the image is a
// fresh renderer's.
TEST(IncrementalUpdate, AChangedMeshRebuildsOnlyItsOwnBspTree) {
    auto ball = [](double radius, int segments, const glm::dvec3& centre, ObjectId id) {
        Mesh mesh;
        ProceduralMesh description;
        description.shape = MeshShape::Sphere;
        description.radius = radius;
        description.segments = segments;
        description.rings = segments / 2;
        generateMesh(description, mesh);
        mesh.transform = glm::translate(glm::dmat4(1.0), centre);
        mesh.color = glm::vec4(0.3f, 0.6f, 0.9f, 0.4f);
        mesh.id = id;
        return mesh;
    };
    Scene scene = headOnScene(32, 16, false);
    scene.volumes.push_back(gelBox(glm::dvec3(0.3, 0.5, 0.9), 0.02));
    scene.render.intraSlabOrder = IntraSlabOrder::Bsp;
    scene.meshes = {ball(8.0, 16, {14.0, 14.0, 30.0}, 11), ball(8.0, 16, {50.0, 20.0, 34.0}, 12),
                    ball(6.0, 12, {32.0, 50.0, 28.0}, 13)};
    render(scene);  // makes the shared context current
    SlabRenderer renderer;
    renderer.setScene(scene);
    renderer.render(scene);
    ASSERT_EQ(renderer.stats().bspTreesBuilt, 3);
    ASSERT_EQ(renderer.stats().bspGroups, 3);
    scene.meshes[1] = ball(9.0, 20, {50.0, 20.0, 34.0}, 12);
    ChangeReport changes;
    changes.addObject(12, Change::Geometry);
    renderer.update(scene, changes);
    renderer.render(scene);
    EXPECT_EQ(renderer.stats().bspTreesBuilt, 1);
    Image kept, fresh = render(scene);
    renderer.readImage(kept);
    EXPECT_TRUE(sameBytes(kept, fresh));
}

// The viewer draws the document's scene at its window's size and quality
// without editing the scene: render(scene, settings) draws as a scene with
// those settings would, and leaves the scene as it was.
TEST(IncrementalUpdate, RendersWithTheSettingsGivenInsteadOfTheScenes) {
    const Scene scene = threeMeshScene();
    Scene resized = scene;
    resized.render.width = 20;
    resized.render.height = 14;
    resized.render.slices = 9;
    resized.render.msaa = 4;
    render(scene);  // makes the shared context current
    SlabRenderer renderer;
    renderer.setScene(scene);
    renderer.render(scene, resized.render);
    Image image;
    renderer.readImage(image);
    EXPECT_TRUE(sameBytes(image, render(resized)));
    EXPECT_EQ(renderer.stats().slices, 9);
    // The scene's own settings again, the next frame.
    renderer.render(scene);
    renderer.readImage(image);
    EXPECT_TRUE(sameBytes(image, render(scene)));
}
