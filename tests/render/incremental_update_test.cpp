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
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

bool sameBytes(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(a.pixels[0])) == 0;
}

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
