// Picking on anatomy: the head CT of prosthesis_fit, whose bone preset is
// translucent (the opacity along a ray over the temple stays under 0.5). A
// click on bone lands on the bone's outer surface, found on the CT alone (the
// first point along the ray where the scalar passes the preset's bone ramp);
// a click on air beside the head is refused.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

#include "io/scene_file.h"
#include "planning/picking.h"
#include "render/reference/exact_volume_integration.h"

namespace dovetail {
namespace {

// The preset's bone ramp starts here (its point [200, ..., 0]; the opacity
// rises from it to 0.03 at 350 HU): the bone's outer surface on the CT.
constexpr double kBoneScalar = 200.0;
constexpr int kSize = 512;  // the scene's view
// The rows above the face in that view: the cranium (forehead, temple, vault).
// Below, the nose and lips' soft tissue and the sinuses' thin bone put
// translucent rays' picks in the soft tissue seen before the bone (not checked
// here; docs/design.md, picking).
constexpr int kCraniumRows = 320;

// The first distance along `ray` where the CT's trilinear value passes
// `level`, marched in 0.02 mm steps (a fiftieth of the finest voxel), or -1.
double firstAbove(const Volume& volume, const Ray& ray, double level) {
    const glm::dmat4 toIndex = glm::inverse(volume.indexToWorld());
    bool entered = false;
    for (double t = 0.0; t < 2000.0; t += 0.02) {
        bool inside = false;
        const double value = volume.sampleIndex(glm::dvec3(toIndex * glm::dvec4(ray.at(t), 1.0)), inside);
        if (inside && value >= level) return t;
        if (entered && !inside) break;
        entered = entered || inside;
    }
    return -1.0;
}

class PickingAnatomy : public ::testing::Test {
protected:
    void SetUp() override {
        if (!std::filesystem::exists(std::string(DOVETAIL_SOURCE) + "/sample_data/generated"))
            GTEST_SKIP() << "sample_data/generated is missing (./run makes it)";
        scene = loadSceneFile(std::string(DOVETAIL_SOURCE) + "/sample_data/scenes/prosthesis_fit.json");
        scene.meshes.clear();  // the patient's side of a landmark: volumes only
        spacing = glm::length(glm::dvec3(scene.volumes[0].indexToWorld()[2]));
    }
    Scene scene;
    double spacing = 0;  // mm between slices, the CT's coarsest axis
};

// What the ray accumulates through the CT, as the picker integrates it.
double totalOpacity(const Scene& scene, const Ray& ray) {
    ExactVolumeIntegration integration(scene.volumes, PickOptions().stepFraction, 0.0);
    VolumeOnRay on[kMaxVolumes];
    integration.onRay(ray.origin, ray.direction, 0.0, 1e9, on);
    if (on[0].tEnter > on[0].tExit) return 0.0;
    glm::dvec3 color(0.0);
    double transmittance = 1.0;
    integration.integrate(on, 0.0, on[0].tExit, color, transmittance);
    return 1.0 - transmittance;
}

// Over a grid of the view, every pixel whose ray meets bone. The translucent
// ones of the cranium (total under 0.5: the old absolute 0.5 rule refused
// them, the temple's among them) all land within two voxels (1.5 mm slices) of the surface; of
// the rest, most do (grazing rays through the face's thin bone and sinuses
// meet the 200 HU level far from where the opacity gathers).
TEST_F(PickingAnatomy, AClickOnBoneLandsWithinTwoVoxelsOfItsOuterSurface) {
    ScenePicker picker(scene);
    int bone = 0, translucent = 0, translucentWithin = 0, within = 0;
    for (int py = 8; py < kSize; py += 16)
        for (int px = 8; px < kSize; px += 16) {
            const Ray ray = pixelRay(scene.camera, kSize, kSize, px + 0.5, py + 0.5);
            const double surface = firstAbove(scene.volumes[0], ray, kBoneScalar);
            if (surface < 0) continue;
            ++bone;
            const Pick pick = picker.pick(ray);
            ASSERT_EQ(pick.kind, PickedKind::Volume) << px << ", " << py;
            const double offset = pick.distance - surface;
            const bool near = offset > -spacing && offset < 2.0 * spacing;
            if (py < kCraniumRows && totalOpacity(scene, ray) < 0.5) {
                ++translucent;
                translucentWithin += near;
                EXPECT_TRUE(near) << "translucent pixel " << px << ", " << py << ": " << offset << " mm";
            }
            if (near) ++within;
            else std::cerr << "pixel " << px << ", " << py << ": " << offset << " mm from the surface\n";
        }
    std::cerr << bone << " bone pixels, " << within << " within two voxels (" << spacing << " mm); translucent "
              << translucent << ", " << translucentWithin << " within\n";
    ASSERT_GT(translucent, 10);
    EXPECT_GE(within, bone * 3 / 4);
}

TEST_F(PickingAnatomy, AClickOnAirBesideTheHeadIsRefused) {
    ScenePicker picker(scene);
    for (double px : {8.5, 100.5})
        EXPECT_EQ(picker.pick(pixelRay(scene.camera, kSize, kSize, px, 256.5)).kind, PickedKind::Nothing) << px;
}

}  // namespace
}  // namespace dovetail
