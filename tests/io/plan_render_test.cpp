// A plan saved from an edited document renders bit for bit like the document's
// scene (SlabRenderer through OSMesa, pixels compared as floats, exactly).
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "edit/document.h"
#include "edit/scene_commands.h"
#include "io/plan_file.h"
#include "io/scene_file.h"
#include "scene/transform.h"
#include "tests/io/plan_test_files.h"
#include "tests/io/scene_difference.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;
namespace fs = std::filesystem;

namespace {

bool sameBits(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(glm::vec4)) == 0;
}

TEST(PlanRender, TheReloadedPlanRendersBitIdentically) {
    fs::path root = planScratch("render");
    const Scene original = loadSceneFile(writePlanTestStudy(root));
    Document document(original);
    const Scene& scene = document.scene();
    ObjectId ct = scene.volumes[0].id, plate = scene.meshes[0].id, pin = scene.meshes[1].id, ring = scene.meshes[2].id;
    // A drag of the plate, the pin lit (it was read unlit), the ring recoloured,
    // a bone window on the CT and a new view.
    document.beginGesture();
    for (double step = 1; step <= 3; ++step)
        document.execute(std::make_unique<SetMeshPose>(
            plate, composeTransform({step / 3, -step / 7, 1.0 + step / 11}, {10 * step, 5, 0}, {1, 1, 1})));
    document.endGesture();
    document.execute(std::make_unique<SetMeshAppearance>(pin, MeshAppearance{{1.0f, 0.8f, 0.2f, 0.6f}, true}));
    document.execute(std::make_unique<SetMeshAppearance>(ring, MeshAppearance{{0.2f, 0.9f, 0.4f, 0.35f}, true}));
    TransferFunction bone = scene.volumes[0].transfer;
    bone.points.insert(bone.points.begin() + 1, {200.0 / 3, {0.9, 0.85, 0.7, 0.05}});
    document.execute(std::make_unique<SetVolumeTransferFunction>(ct, bone));
    Camera camera = scene.camera;
    camera.eye = {-25.0 / 3, 31.0 / 7, 44.0 / 3};
    document.execute(std::make_unique<SetCamera>(camera));

    fs::path plan = root / "plans" / "plan.json";
    fs::create_directories(plan.parent_path());
    savePlanFile(document.scene(), plan.string());
    Scene reloaded = loadSceneFile(plan.string());
    ASSERT_TRUE(fs::equivalent(fs::path(reloaded.volumes[0].source.file.directory) / reloaded.volumes[0].source.file.name,
                               root / "data" / "ct.json"));

    Image edited = render(document.scene());
    Image fromPlan = render(reloaded);
    EXPECT_TRUE(sameBits(edited, fromPlan));
    // Not a vacuous equality: the edits show.
    EXPECT_FALSE(sameBits(edited, render(original)));
}

}  // namespace
