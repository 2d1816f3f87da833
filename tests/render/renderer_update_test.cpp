// RendererUpdate: the one place the replay and the viewer bring a renderer up
// to date with a Document's edits. An edit that the renderer reads each frame
// or updates in place sends no triangle again, and the frame is a fresh
// renderer's of the edited scene.
#include <cstring>

#include <gtest/gtest.h>

#include "edit/document.h"
#include "edit/scene_commands.h"
#include "render/renderer_update.h"
#include "render/slab_renderer.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

Scene gelWithSquares() {
    Scene scene = headOnScene(24, 16, false);
    scene.volumes.push_back(gelBox(glm::dvec3(0.3, 0.5, 0.9), 0.02));
    scene.meshes.push_back(flatSquare(32.1, 40.0, glm::vec4(1.0f, 0.6f, 0.1f, 0.5f)));
    scene.meshes.push_back(flatSquare(10.0, 30.0, glm::vec4(0.2f, 0.9f, 0.4f, 1.0f)));
    return scene;
}

}  // namespace

TEST(RendererUpdate, UploadsOnceThenOnlyWhatTheEditsNeed) {
    render(gelWithSquares());  // makes the shared context current
    Document document(gelWithSquares());
    SlabRenderer renderer;
    RendererUpdate update;
    update.apply(renderer, document.scene(), document.changes());
    document.clearChanges();
    const uint64_t uploaded = renderer.meshBuffers().trianglesUploaded();
    EXPECT_EQ(uploaded, 4u);  // the first call: both squares, two triangles each

    const ObjectId square = document.scene().meshes[0].id, gel = document.scene().volumes[0].id;
    TransferFunction morePoints = document.scene().volumes[0].transfer;
    morePoints.points.insert(morePoints.points.begin() + 1, TransferPoint{0.5, glm::dvec4(0.2, 0.9, 0.2, 0.01)});
    std::unique_ptr<Command> edits[] = {std::make_unique<SetMeshVisibility>(square, false),
                                        std::make_unique<SetVolumeTransferFunction>(gel, morePoints),
                                        std::make_unique<SetVolumeVisibility>(gel, false)};
    for (auto& edit : edits) {
        ASSERT_TRUE(document.execute(std::move(edit)));
        update.apply(renderer, document.scene(), document.changes());
        document.clearChanges();
        EXPECT_EQ(renderer.meshBuffers().trianglesUploaded(), uploaded);  // no mesh sent again
        renderer.render(document.scene());
        Image kept;
        renderer.readImage(kept);
        EXPECT_TRUE(sameBytes(kept, render(document.scene())));
    }
}
