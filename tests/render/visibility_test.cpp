// Visibility and opacity scale: a hidden mesh or volume renders exactly as the
// scene without it (every intra-slab order), and the opacity scale multiplies
// the extinction in the GL renderer and in the reference alike.
#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "render/reference/reference_renderer.h"
#include "render/slab_renderer.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

const glm::dvec3 kGel(0.3, 0.5, 0.9), kBackground(0.1, 0.1, 0.1);
const glm::vec4 kTranslucent(1.0f, 0.6f, 0.1f, 0.5f), kOpaque(0.2f, 0.9f, 0.4f, 1.0f);
const double kAlpha = 0.02;

// Byte for byte: the images' floats are compared as stored.
// Two gels (the second smaller, off to one side and in front), two
// translucent squares in one slab and an opaque one behind part of them.
Scene busyScene(IntraSlabOrder order) {
    Scene scene = headOnScene(24, 32, false);
    scene.background = kBackground;
    scene.render.intraSlabOrder = order;
    scene.render.attenuationCorrection = true;
    scene.volumes.push_back(gelBox(kGel, kAlpha));
    Volume second = gelBox(glm::dvec3(0.9, 0.2, 0.1), 0.05);
    second.transform = glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(20.0, 10.0, 30.0)), glm::dvec3(0.5));
    scene.volumes.push_back(second);
    scene.meshes.push_back(flatSquare(32.1, 40.0, kTranslucent));
    Mesh tilted = flatSquare(32.4, 30.0, glm::vec4(0.1f, 0.8f, 0.3f, 0.4f));
    tilted.transform = tilted.transform * glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(1.0, 0.0, 0.0));
    scene.meshes.push_back(tilted);
    Mesh opaque = flatSquare(10.0, 30.0, kOpaque);
    opaque.transform[3].x += 10.0;
    scene.meshes.push_back(opaque);
    return scene;
}

const IntraSlabOrder kOrders[] = {IntraSlabOrder::None, IntraSlabOrder::Bsp, IntraSlabOrder::Adaptive,
                                  IntraSlabOrder::PerPixel};

}  // namespace

TEST(Visibility, HiddenMeshRendersAsTheSceneWithoutIt) {
    for (IntraSlabOrder order : kOrders)
        for (size_t hidden = 0; hidden < 3; ++hidden) {
            Scene scene = busyScene(order);
            Scene without = scene;
            without.meshes.erase(without.meshes.begin() + static_cast<std::ptrdiff_t>(hidden));
            scene.meshes[hidden].visible = false;
            Image shown = render(without), withHidden = render(scene);
            EXPECT_TRUE(sameBytes(withHidden, shown)) << "order " << int(order) << ", mesh " << hidden;
            // And the mesh does show when visible (else the test proves nothing).
            scene.meshes[hidden].visible = true;
            EXPECT_FALSE(sameBytes(render(scene), shown)) << "order " << int(order) << ", mesh " << hidden;
        }
}

TEST(Visibility, HiddenVolumeRendersAsTheSceneWithoutIt) {
    for (IntraSlabOrder order : kOrders)
        for (size_t hidden = 0; hidden < 2; ++hidden)
            for (bool byScale : {false, true}) {
                Scene scene = busyScene(order);
                Scene without = scene;
                without.volumes.erase(without.volumes.begin() + static_cast<std::ptrdiff_t>(hidden));
                if (byScale) scene.volumes[hidden].opacityScale = 0.0;
                else scene.volumes[hidden].visible = false;
                Image withHidden = render(scene), shown = render(without);
                // Left out of the generated shader, so the other volume has
                // the same slot, code and uniforms as without it: the same bytes.
                EXPECT_TRUE(sameBytes(withHidden, shown))
                    << "order " << int(order) << ", volume " << hidden << (byScale ? ", scale 0" : ", hidden");
            }
    // Both hidden: the meshes alone (no slices at all).
    Scene scene = busyScene(IntraSlabOrder::None);
    Scene without = scene;
    without.volumes.clear();
    for (Volume& volume : scene.volumes) volume.visible = false;
    EXPECT_TRUE(sameBytes(render(scene), render(without)));
    EXPECT_EQ(renderStats(scene).slices, 0);
}

// Pre-integrated too: slot i's table is its volume's (the two gels differ in
// colour and opacity, so the other volume's table would show), on units after
// every volume's, so hiding one leaves the same bytes as leaving it out.
TEST(Visibility, HiddenVolumeRendersAsTheSceneWithoutItPreintegrated) {
    for (IntraSlabOrder order : {IntraSlabOrder::None, IntraSlabOrder::Bsp})
        for (size_t hidden = 0; hidden < 2; ++hidden) {
            Scene scene = busyScene(order);
            scene.render.preintegration = true;
            Scene without = scene;
            without.volumes.erase(without.volumes.begin() + static_cast<std::ptrdiff_t>(hidden));
            scene.volumes[hidden].visible = false;
            EXPECT_TRUE(sameBytes(render(scene), render(without))) << "order " << int(order) << ", volume " << hidden;
        }
}

// Opacity scale s multiplies the extinction: a gel of opacity a per mm at
// scale s is Beer-Lambert with s * extinction(a). Quad in the gel, seen with
// the slab correction: GL within float32 (2e-4, as in reference_test.cpp),
// the exact reference within its 1e-4 there.
TEST(Visibility, OpacityScaleMultipliesTheExtinction) {
    const double z = 31.3;
    for (double scale : {0.5, 1.0, 2.0}) {
        Scene scene = headOnScene(16, 64, true);
        scene.render.attenuationCorrection = true;
        scene.background = kBackground;
        scene.volumes.push_back(gelBox(kGel, kAlpha));
        scene.volumes[0].opacityScale = scale;
        scene.meshes.push_back(flatSquare(z, 40.0, kTranslucent));
        double sigma = scale * extinction(kAlpha);
        double front = kBoxSize - z, behind = z;
        double e1 = std::exp(-sigma * front), e2 = std::exp(-sigma * behind);
        glm::dvec3 quad(kTranslucent), afterQuad = kGel * (1 - e2) + e2 * kBackground;
        double a = kTranslucent.a;
        glm::dvec3 expected = kGel * (1 - e1) + e1 * (a * quad + (1 - a) * afterQuad);
        glm::dvec3 gl(render(scene).at(8, 8));
        ReferenceOptions options;
        options.mode = ReferenceMode::Exact;
        glm::dvec3 reference(renderReference(scene, options).at(8, 8));
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(gl[c], expected[c], 2e-4) << "scale " << scale;
            EXPECT_NEAR(reference[c], expected[c], 1e-4) << "scale " << scale;
        }
    }
}

// Scale 1 is the transfer function as it stands: the default, so an image
// with it set explicitly is the same bytes as one that never mentions it,
// and a scale just off 1 is not (the factor reaches the image).
TEST(Visibility, OpacityScaleOneLeavesTheImageAsItWas) {
    Scene scene = busyScene(IntraSlabOrder::None);
    Image before = render(scene);
    for (Volume& volume : scene.volumes) volume.opacityScale = 1.0;
    EXPECT_TRUE(sameBytes(render(scene), before));
    scene.volumes[0].opacityScale = 0.9;
    EXPECT_FALSE(sameBytes(render(scene), before));
}

// A transfer function of zero opacity everywhere adds nothing either: the
// volume is left out like a hidden one (and, in both renderers, sets no slices).
TEST(Visibility, TransparentVolumeRendersAsTheSceneWithoutIt) {
    for (IntraSlabOrder order : kOrders)
        for (size_t transparent = 0; transparent < 2; ++transparent) {
            Scene scene = busyScene(order);
            Scene without = scene;
            without.volumes.erase(without.volumes.begin() + static_cast<std::ptrdiff_t>(transparent));
            for (TransferPoint& point : scene.volumes[transparent].transfer.points) point.rgba.a = 0.0;
            EXPECT_TRUE(sameBytes(render(scene), render(without))) << "order " << int(order) << ", volume " << transparent;
        }
    Scene scene = busyScene(IntraSlabOrder::None);
    Scene without = scene;
    without.volumes.clear();
    for (Volume& volume : scene.volumes)
        for (TransferPoint& point : volume.transfer.points) point.rgba.a = 0.0;
    EXPECT_TRUE(sameBytes(render(scene), render(without)));
    ReferenceOptions options;
    options.mode = ReferenceMode::Slab;
    scene.render.width = scene.render.height = without.render.width = without.render.height = 12;
    EXPECT_TRUE(sameBytes(renderReference(scene, options), renderReference(without, options)));
}

// The medium programs are built per set of contributing volumes and kept:
// hiding a volume builds once, showing it again builds nothing, and a frame
// with the same set builds nothing.
TEST(Visibility, ProgramsAreBuiltOncePerSetOfContributingVolumes) {
    Scene scene = busyScene(IntraSlabOrder::None);
    render(scene);  // the shared context, current
    SlabRenderer renderer;
    renderer.setScene(scene);
    renderer.render(scene);
    EXPECT_EQ(renderer.stats().mediumProgramsBuilt, 1);  // both volumes, by setScene
    renderer.render(scene);
    EXPECT_EQ(renderer.stats().mediumProgramsBuilt, 1);
    scene.volumes[0].visible = false;
    renderer.render(scene);
    EXPECT_EQ(renderer.stats().mediumProgramsBuilt, 2);  // the second alone
    scene.volumes[0].visible = true;
    scene.volumes[1].opacityScale = 0.5;  // the same set: a uniform, no program
    renderer.render(scene);
    EXPECT_EQ(renderer.stats().mediumProgramsBuilt, 2);
    Image image;
    renderer.readImage(image);
    EXPECT_TRUE(sameBytes(image, render(scene)));  // the kept programs' uniforms are today's
    scene.volumes[1].visible = false;
    renderer.render(scene);
    EXPECT_EQ(renderer.stats().mediumProgramsBuilt, 3);  // the first alone
}

// render.preintegration is in the programs' key: toggling it on a live
// renderer draws what a fresh one draws, and toggling back rebuilds nothing.
TEST(Visibility, PreintegrationTogglePicksItsOwnPrograms) {
    Scene scene = busyScene(IntraSlabOrder::None);
    Scene preintegrated = scene;
    preintegrated.render.preintegration = true;
    const Image plain = render(scene), withTables = render(preintegrated);  // the shared context, current
    ASSERT_FALSE(sameBytes(plain, withTables));  // else the toggle proves nothing
    SlabRenderer renderer;
    renderer.setScene(scene);
    Image image;
    for (int round = 0; round < 2; ++round) {
        renderer.render(scene, preintegrated.render);
        renderer.readImage(image);
        EXPECT_TRUE(sameBytes(image, withTables)) << "round " << round;
        renderer.render(scene, scene.render);
        renderer.readImage(image);
        EXPECT_TRUE(sameBytes(image, plain)) << "round " << round;
    }
    EXPECT_EQ(renderer.stats().mediumProgramsBuilt, 2);  // one set each way
}

TEST(Visibility, ReferenceLeavesOutHiddenObjects) {
    Scene scene = busyScene(IntraSlabOrder::None);
    scene.render.width = scene.render.height = 12;
    ReferenceOptions options;
    options.mode = ReferenceMode::Slab;
    Scene without = scene;
    without.meshes.erase(without.meshes.begin());
    without.volumes.erase(without.volumes.begin() + 1);
    scene.meshes[0].visible = false;
    scene.volumes[1].visible = false;
    EXPECT_TRUE(sameBytes(renderReference(scene, options), renderReference(without, options)));
}
