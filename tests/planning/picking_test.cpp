// Picking against analytic scenes: a sphere mesh (a ray at its pole vertex,
// rays at random points of it), box volumes (a homogeneous medium: where the
// opacity reaches a share of the ray's total, in closed form; a step transfer
// function: at the face), faint media picked, air refused.
#include <cmath>
#include <random>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "planning/picking.h"
#include "scene/procedural.h"

namespace dovetail {
namespace {

constexpr double kRadius = 20.0;
constexpr int kRings = 16, kSegments = 32;

glm::dmat4 spherePose() {
    return glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(10, 20, 30)), 0.6, glm::normalize(glm::dvec3(1, 2, 3)));
}

Mesh sphereMesh() {
    Mesh mesh;
    ProceduralMesh description;
    description.shape = MeshShape::Sphere;
    description.radius = kRadius;
    description.rings = kRings;
    description.segments = kSegments;
    generateMesh(description, mesh);
    mesh.id = 7;
    mesh.name = "sphere";
    mesh.transform = spherePose();
    return mesh;
}

// A grid of `dims` voxels 1 mm apart, index (0,0,0) at `corner` (world), with
// `value(x, y, z)` and a transfer function from scalar to opacity.
Volume boxVolume(glm::ivec3 dims, glm::dvec3 corner, double (*value)(int, int, int), TransferFunction transfer) {
    Volume volume;
    volume.id = 3;
    volume.name = "box";
    volume.dims = dims;
    volume.voxels.allocate(ScalarType::Float32, size_t(dims.x) * dims.y * dims.z);
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x)
                volume.voxels.set((size_t(z) * dims.y + y) * dims.x + x, float(value(x, y, z)));
    volume.transform = glm::translate(glm::dmat4(1.0), corner);
    volume.transfer = transfer;
    return volume;
}

TransferFunction ramp(double low, double high, double alpha) {
    TransferFunction transfer;
    transfer.points = {{low, glm::dvec4(1, 1, 1, 0)}, {high, glm::dvec4(1, 1, 1, alpha)}};
    transfer.unitDistance = 1.0;
    return transfer;
}

TEST(Picking, ARayAtTheSpherePoleHitsThePoleVertex) {
    Scene scene;
    scene.meshes.push_back(sphereMesh());
    const glm::dvec3 pole(spherePose() * glm::dvec4(0, 0, kRadius, 1));
    const glm::dvec3 normal = glm::dmat3(spherePose()) * glm::dvec3(0, 0, 1);
    Pick pick = ScenePicker(scene).pick({pole + 100.0 * normal, -normal});
    ASSERT_EQ(pick.kind, PickedKind::Mesh);
    EXPECT_EQ(pick.object, 7u);
    // Rounding of a rotation and translation of 50 mm: ~1e-14 mm; 1e-9 leaves room.
    EXPECT_NEAR(pick.distance, 100.0, 1e-9);
    EXPECT_NEAR(glm::length(pick.world - pole), 0.0, 1e-9);
    EXPECT_NEAR(glm::length(pick.local - glm::dvec3(0, 0, kRadius)), 0.0, 1e-9);
}

TEST(Picking, RaysAtASphereHitItsNearSideOnTheFacets) {
    Scene scene;
    scene.meshes.push_back(sphereMesh());
    ScenePicker picker(scene);
    const glm::dvec3 centre(spherePose() * glm::dvec4(0, 0, 0, 1));
    // The facets' vertices lie on the sphere; a facet spans at most pi / rings
    // in latitude and 2 pi / segments in longitude, so no point of it is
    // farther than their sum in angle from its vertices and its plane is at
    // least R cos(that) from the centre.
    const double inner = kRadius * std::cos(M_PI / kRings + 2 * M_PI / kSegments);
    std::mt19937 random(13);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        glm::dvec3 eye = centre + 200.0 * glm::normalize(glm::dvec3(unit(random), unit(random), unit(random)));
        glm::dvec3 aim = centre + 0.9 * kRadius * glm::dvec3(unit(random), unit(random), unit(random)) / std::sqrt(3.0);
        Ray ray{eye, glm::normalize(aim - eye)};
        Pick pick = picker.pick(ray);
        ASSERT_EQ(pick.kind, PickedKind::Mesh) << trial;
        double radius = glm::length(pick.world - centre);
        EXPECT_LE(radius, kRadius + 1e-9);
        EXPECT_GE(radius, inner);
        EXPECT_LT(glm::dot(pick.world - centre, ray.direction), 0.0) << "the far side was picked";
        // The mesh-local point is the world point in the mesh's frame.
        glm::dvec3 world(spherePose() * glm::dvec4(pick.local, 1.0));
        EXPECT_NEAR(glm::length(world - pick.world), 0.0, 1e-9);
    }
}

double one(int, int, int) { return 1.0; }

TEST(Picking, AHomogeneousVolumeIsPickedWhereItsOpacityReachesAShareOfTheRaysTotal) {
    // Opacity `alpha` per mm: sigma = -ln(1 - alpha) per mm. Through the box's
    // 16 mm the ray accumulates total = 1 - exp(-16 sigma); from the face the
    // opacity 1 - exp(-sigma s) reaches fraction * total at
    // s = -ln(1 - fraction * total) / sigma.
    Scene scene;
    // 0.2 per mm is dense (total 0.97); 0.01 per mm is faint (total 0.15,
    // never reaching 0.5: the old absolute threshold refused it).
    for (double alpha : {0.2, 0.01}) {
        scene.volumes = {boxVolume({8, 8, 16}, {100, 0, 0}, one, ramp(0.0, 1.0, alpha))};
        const double sigma = -std::log(1.0 - alpha);
        const double total = 1.0 - std::exp(-16.0 * sigma);
        // Bounds reach half a voxel beyond the centres: z from -0.5 mm.
        const Ray ray{{103.25, 4.5, -50.0}, {0, 0, 1}};
        for (double fraction : {0.25, 0.5}) {
            PickOptions options;
            options.surfaceFraction = fraction;
            Pick pick = ScenePicker(scene, options).pick(ray);
            ASSERT_EQ(pick.kind, PickedKind::Volume) << alpha;
            EXPECT_EQ(pick.object, 3u);
            const double depth = -std::log(1.0 - fraction * total) / sigma;
            // A homogeneous medium is composited exactly (Beer-Lambert in each
            // half step), both times: only rounding, ~1e-14 mm.
            EXPECT_NEAR(pick.distance, 49.5 + depth, 1e-9) << alpha << " " << fraction;
            EXPECT_NEAR(pick.world.z, -0.5 + depth, 1e-9);
        }
        // Outside the box: nothing.
        EXPECT_EQ(ScenePicker(scene).pick({{90, 4.5, -50}, {0, 0, 1}}).kind, PickedKind::Nothing);
    }
}

TEST(Picking, ARayAccumulatingLessThanTheAirFloorIsRefused) {
    // 1e-4 per mm over 16 mm: total 1 - (1 - 1e-4)^16 ~ 0.0016, under a floor
    // of 0.01 (refused) and over one of 0.001 (picked).
    Scene scene;
    scene.volumes.push_back(boxVolume({8, 8, 16}, {100, 0, 0}, one, ramp(0.0, 1.0, 1e-4)));
    const Ray ray{{103.25, 4.5, -50.0}, {0, 0, 1}};
    EXPECT_EQ(ScenePicker(scene).pick(ray).kind, PickedKind::Nothing);
    PickOptions options;
    options.airOpacity = 0.001;
    EXPECT_EQ(ScenePicker(scene, options).pick(ray).kind, PickedKind::Volume);
    options.surfaceFraction = 1.0;
    EXPECT_THROW(ScenePicker(scene, options), std::invalid_argument);
}

// 1 inside voxels 4..11 on each axis, 0 outside: trilinear sampling crosses
// 0.5 half way between voxel 3 and voxel 4, at index 3.5: the box's face.
double cube(int x, int y, int z) {
    auto in = [](int i) { return i >= 4 && i <= 11; };
    return in(x) && in(y) && in(z) ? 1.0 : 0.0;
}

TEST(Picking, AStepTransferFunctionIsPickedAtTheBoxFace) {
    Scene scene;
    // Opacity 0 up to scalar 0.45, full (the largest opacity, kMaxOpacity) from
    // 0.55: extinction -ln(1e-7) ~ 16.1 per mm there.
    scene.volumes.push_back(boxVolume({16, 16, 16}, {-50, 0, 0}, cube, ramp(0.45, 0.55, 1.0)));
    const Ray ray{{-100, 7, 7}, {1, 0, 0}};  // through voxel centres in y and z: only x interpolates
    Pick pick = ScenePicker(scene).pick(ray);
    ASSERT_EQ(pick.kind, PickedKind::Volume);
    const double face = -50 + 3.5;
    // No opacity before the scalar reaches 0.45 (index 3.45); past 0.55
    // (index 3.55) the full extinction reaches ln 2 within ln 2 / 16.1 mm.
    const double fullExtinction = -std::log(1.0 - kMaxOpacity);
    EXPECT_GE(pick.world.x, face - 0.05);
    EXPECT_LE(pick.world.x, face + 0.05 + std::log(2.0) / fullExtinction);
}

TEST(Picking, TheNearerOfMeshAndVolumeWinsAndHiddenObjectsAreNotPicked) {
    Scene scene;
    scene.meshes.push_back(sphereMesh());
    const glm::dvec3 centre(spherePose() * glm::dvec4(0, 0, 0, 1));
    // A homogeneous 8 mm box in front of the sphere (towards -z), 60 to 52 mm before its centre.
    scene.volumes.push_back(boxVolume({8, 8, 8}, centre + glm::dvec3(-3.5, -3.5, -59.5), one, ramp(0.0, 1.0, 0.2)));
    const Ray ray{centre - glm::dvec3(0, 0, 100), {0, 0, 1}};
    EXPECT_EQ(ScenePicker(scene).pick(ray).kind, PickedKind::Volume);
    scene.volumes[0].visible = false;
    EXPECT_EQ(ScenePicker(scene).pick(ray).kind, PickedKind::Mesh);
    scene.volumes[0].visible = true;
    scene.volumes[0].opacityScale = 0.0;
    EXPECT_EQ(ScenePicker(scene).pick(ray).kind, PickedKind::Mesh);
    scene.meshes[0].visible = false;
    EXPECT_EQ(ScenePicker(scene).pick(ray).kind, PickedKind::Nothing);
    // A faint volume in front (its opacity under a quarter all through: the mesh counts opaque) lets the mesh be picked.
    scene.meshes[0].visible = true;
    scene.volumes[0].opacityScale = 0.01;
    EXPECT_EQ(ScenePicker(scene).pick(ray).kind, PickedKind::Mesh);
}

// A landmark's two sides: the volume looked through for the mesh behind it,
// the mesh looked through for the volume, and another mesh than the one asked
// for not picked.
TEST(Picking, TheOptionsLimitWhatIsPickedAndLookThroughTheRest) {
    Scene scene;
    scene.meshes.push_back(sphereMesh());
    const glm::dvec3 centre(spherePose() * glm::dvec4(0, 0, 0, 1));
    scene.volumes.push_back(boxVolume({8, 8, 8}, centre + glm::dvec3(-3.5, -3.5, -59.5), one, ramp(0.0, 1.0, 0.2)));
    const Ray ray{centre - glm::dvec3(0, 0, 150), {0, 0, 1}};  // the nearer sphere below spans 100 to 60 mm before
    PickOptions meshesOnly;
    meshesOnly.volumes = false;
    const Pick onMesh = ScenePicker(scene, meshesOnly).pick(ray);
    EXPECT_EQ(onMesh.kind, PickedKind::Mesh);
    EXPECT_EQ(onMesh.object, scene.meshes[0].id);
    // The volume in front would win otherwise; a sphere nearer than it is looked through when only volumes count.
    Mesh nearer = sphereMesh();
    nearer.id = 8;
    nearer.transform = glm::translate(glm::dmat4(1.0), centre - glm::dvec3(0, 0, 80));
    scene.meshes.push_back(nearer);
    EXPECT_EQ(ScenePicker(scene).pick(ray).object, 8u);
    PickOptions volumesOnly;
    volumesOnly.meshes = false;
    const Pick onVolume = ScenePicker(scene, volumesOnly).pick(ray);
    EXPECT_EQ(onVolume.kind, PickedKind::Volume);
    EXPECT_EQ(onVolume.object, scene.volumes[0].id);
    PickOptions firstMesh = meshesOnly;
    firstMesh.onlyMesh = 7;
    const Pick behind = ScenePicker(scene, firstMesh).pick(ray);
    EXPECT_EQ(behind.object, 7u) << "the nearer mesh is not the one asked for";
    EXPECT_NEAR(behind.distance, onMesh.distance, 1e-12);
}

TEST(Picking, APixelPicksAlongTheCameraRay) {
    Scene scene;
    scene.meshes.push_back(sphereMesh());
    const glm::dvec3 pole(spherePose() * glm::dvec4(0, 0, kRadius, 1));
    const glm::dvec3 normal = glm::dmat3(spherePose()) * glm::dvec3(0, 0, 1);
    scene.camera.eye = pole + 80.0 * normal;
    scene.camera.center = pole;
    scene.camera.up = glm::abs(normal.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    // The centre of an even-sized image is the view axis: through the pole.
    Pick pick = pickPixel(scene, 64, 64, 32.0, 32.0);
    ASSERT_EQ(pick.kind, PickedKind::Mesh);
    EXPECT_NEAR(pick.distance, 80.0, 1e-9);
    EXPECT_THROW(ScenePicker(scene, PickOptions{1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace dovetail
