// Picking on anatomy: the head CT of prosthesis_fit, whose bone preset is
// translucent (over much of the face and the thin bone, the opacity along a
// ray stays under 0.5, where the old absolute rule refused the click). A click
// on bone lands on the bone's outer surface, found on the CT alone: the first
// point along the ray where the scalar passes the preset's bone ramp. A click
// on air beside the head is refused.
#include <cmath>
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

struct Surface {
    double distance = -1.0;  // along the ray; -1: the ray meets no bone
    glm::dvec3 normal{0.0};  // the CT's gradient there, unit
};

double sampleWorld(const Volume& volume, const glm::dmat4& toIndex, const glm::dvec3& point, bool& inside) {
    return volume.sampleIndex(glm::dvec3(toIndex * glm::dvec4(point, 1.0)), inside);
}

// Marched in 0.02 mm steps (a twenty-fifth of the CT's finest voxel).
Surface boneSurface(const Volume& volume, const Ray& ray) {
    const glm::dmat4 toIndex = glm::inverse(volume.indexToWorld());
    Surface surface;
    bool entered = false, inside = false;
    for (double t = 0.0; t < 2000.0; t += 0.02) {
        const double value = sampleWorld(volume, toIndex, ray.at(t), inside);
        if (inside && value >= kBoneScalar) {
            surface.distance = t;
            glm::dvec3 gradient;
            for (int axis = 0; axis < 3; ++axis) {
                glm::dvec3 step(0.0);
                step[axis] = 0.5;
                gradient[axis] = sampleWorld(volume, toIndex, ray.at(t) + step, inside) -
                                 sampleWorld(volume, toIndex, ray.at(t) - step, inside);
            }
            surface.normal = glm::normalize(gradient);
            return surface;
        }
        if (entered && !inside) break;
        entered = entered || inside;
    }
    return surface;
}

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
    double spacing = 0;  // mm between slices, the CT's coarsest axis (1.5 mm)
};

// Every pixel of a 16-pixel grid over the view whose ray meets bone (the head
// holder's too). The pick's depth under the surface is measured across it
// (along the normal: a grazing ray enters the bone's opacity far along the
// ray but near the surface) and must lie within one voxel above and two below
// it. Measured: 299 of 315 rays (94.9%), 62 of 70 translucent ones (total
// under 0.5: the old absolute 0.5 rule refused all 70); the rest are picked in
// soft tissue seen before the bone (the face) or in bone behind a graze. The
// shares asked are those, less a margin (a ray or two of the grid, not a
// bound from the maths). docs/design.md, picking.
TEST_F(PickingAnatomy, AClickOnBoneLandsWithinTwoVoxelsOfItsOuterSurface) {
    ScenePicker picker(scene);
    int bone = 0, within = 0, translucent = 0, translucentWithin = 0;
    for (int py = 8; py < kSize; py += 16)
        for (int px = 8; px < kSize; px += 16) {
            const Ray ray = pixelRay(scene.camera, kSize, kSize, px + 0.5, py + 0.5);
            const Surface surface = boneSurface(scene.volumes[0], ray);
            if (surface.distance < 0) continue;
            const Pick pick = picker.pick(ray);
            const double depth = (pick.distance - surface.distance) * std::abs(glm::dot(surface.normal, ray.direction));
            const bool near = pick.kind == PickedKind::Volume && depth > -spacing && depth < 2.0 * spacing;
            ++bone;
            within += near;
            if (totalOpacity(scene, ray) < 0.5) {
                ++translucent;
                translucentWithin += near;
            }
        }
    std::cerr << bone << " bone rays, " << within << " within; translucent " << translucent << ", "
              << translucentWithin << " within\n";
    ASSERT_GT(translucent, 50);  // the clicks the old rule refused are among them
    EXPECT_GE(within, 0.9 * bone);
    EXPECT_GE(translucentWithin, 0.85 * translucent);
}

TEST_F(PickingAnatomy, AClickOnAirBesideTheHeadIsRefused) {
    ScenePicker picker(scene);
    // Left of the face and above the skull (no medium along them: total 0).
    for (glm::dvec2 pixel : {glm::dvec2(100.5, 256.5), glm::dvec2(8.5, 8.5), glm::dvec2(300.5, 100.5)})
        EXPECT_EQ(picker.pick(pixelRay(scene.camera, kSize, kSize, pixel.x, pixel.y)).kind, PickedKind::Nothing)
            << pixel.x << ", " << pixel.y;
}

}  // namespace
}  // namespace dovetail
