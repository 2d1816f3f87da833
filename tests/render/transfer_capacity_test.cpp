// Issue 10, item 2: a transfer-function point added or removed costs under a
// frame. The medium shaders unroll one term per point (slice_shader.h) and
// hold spare points (transfer_capacity.h): a spare term, delta 0 and segment
// (0, 0), adds 0 * clamp(0, 0, 1) = +0 to rgba, an exact zero, so the image
// is the same bytes with or without spare points, and a point added within
// them builds no shader.
#include <algorithm>
#include <memory>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "edit/change_report.h"
#include "render/slab_renderer.h"
#include "render/transfer_capacity.h"
#include "scene/procedural.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

// A noise volume over the box with four points of different colours, so that
// every segment of its transfer function is drawn; a constant gel beside it
// (another slot: two points, so the slots' capacities differ); a translucent
// ball and square crossing them, the slab correction on (the polygon shader
// samples the medium too).
Scene noiseScene() {
    Scene scene = headOnScene(32, 16, false);
    scene.background = glm::dvec3(0.1);
    scene.render.attenuationCorrection = true;
    Volume noise;
    noise.name = "noise";
    ProceduralVolume description;
    description.shape = VolumeShape::Noise;
    description.dims = glm::ivec3(32);
    description.spacing = glm::dvec3(2.0);
    description.featureSize = 6.0;
    generateVolume(description, noise);
    noise.transfer.points = {{0.1, glm::dvec4(0.1, 0.2, 0.9, 0.0)},
                             {0.35, glm::dvec4(0.2, 0.8, 0.3, 0.04)},
                             {0.6, glm::dvec4(0.9, 0.5, 0.1, 0.1)},
                             {0.9, glm::dvec4(1.0, 1.0, 1.0, 0.02)}};
    noise.id = 1;
    scene.volumes.push_back(noise);
    Volume gel = gelBox(glm::dvec3(0.9, 0.2, 0.1), 0.03);
    gel.transform = glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(20.0, 10.0, 30.0)), glm::dvec3(0.5));
    gel.id = 2;
    scene.volumes.push_back(gel);
    Mesh ball;
    ProceduralMesh sphere;
    sphere.shape = MeshShape::Sphere;
    sphere.radius = 14.0;
    sphere.segments = 24;
    sphere.rings = 12;
    generateMesh(sphere, ball);
    ball.transform = glm::translate(glm::dmat4(1.0), glm::dvec3(28.0, 34.0, 32.0));
    ball.color = glm::vec4(0.3f, 0.6f, 0.9f, 0.4f);
    ball.id = 11;
    scene.meshes.push_back(ball);
    scene.meshes.push_back(flatSquare(30.1, 40.0, glm::vec4(1.0f, 0.6f, 0.1f, 0.5f)));
    scene.meshes.back().id = 12;
    return scene;
}

Image renderWithHeadroom(const Scene& scene, int headroom) {
    render(scene);  // makes the shared context current
    SlabRenderer renderer;
    renderer.setTransferHeadroom(headroom);
    renderer.setScene(scene);
    renderer.render(scene);
    Image image;
    renderer.readImage(image);
    return image;
}

std::string orderName(IntraSlabOrder order) {
    switch (order) {
        case IntraSlabOrder::None: return "storage";
        case IntraSlabOrder::Bsp: return "bsp";
        case IntraSlabOrder::Adaptive: return "adaptive";
        case IntraSlabOrder::PerPixel: return "per-pixel";
    }
    return "?";
}

constexpr IntraSlabOrder kOrders[] = {IntraSlabOrder::None, IntraSlabOrder::Bsp, IntraSlabOrder::Adaptive,
                                      IntraSlabOrder::PerPixel};

}  // namespace

TEST(TransferCapacity, GrowsPastItsCountByTheHeadroomAndNeverShrinks) {
    Scene scene = noiseScene();
    TransferCapacities capacities;
    capacities.setHeadroom(3);
    capacities.reset(scene);
    EXPECT_EQ(capacities.perVolume(), (std::vector<int>{4 + 3, 2 + 3}));
    auto& points = scene.volumes[0].transfer.points;
    for (int added = 1; added <= 3; ++added) {  // up to the capacity: it fits as it is
        points.push_back({1.0 + added, glm::dvec4(0.5)});
        EXPECT_TRUE(capacities.fit(scene)) << added;
        EXPECT_FALSE(capacities.grow(scene)) << added;
    }
    points.push_back({5.0, glm::dvec4(0.5)});  // one past: 8 points
    EXPECT_FALSE(capacities.fit(scene));
    EXPECT_TRUE(capacities.grow(scene));
    EXPECT_EQ(capacities.perVolume(), (std::vector<int>{8 + 3, 2 + 3}));  // the other keeps its own
    points.resize(1);  // removing points keeps the capacity
    EXPECT_FALSE(capacities.grow(scene));
    EXPECT_EQ(capacities.perVolume(), (std::vector<int>{8 + 3, 2 + 3}));
    scene.volumes.pop_back();  // other volumes: set anew
    EXPECT_FALSE(capacities.fit(scene));
    EXPECT_TRUE(capacities.grow(scene));
    EXPECT_EQ(capacities.perVolume(), (std::vector<int>{1 + 3}));
}

// The spare terms add exact zeros: the same bytes in every order, with and
// without pre-integration (whose code holds no point terms, but is built
// from the same capacities), for no spare point, a few, and many.
TEST(TransferCapacity, SparePointsDrawTheSameBytesInEveryOrder) {
    for (bool preintegrated : {false, true})
        for (IntraSlabOrder order : kOrders) {
            Scene scene = noiseScene();
            scene.render.intraSlabOrder = order;
            scene.render.preintegration = preintegrated;
            const std::string what = orderName(order) + (preintegrated ? ", pre-integrated" : "");
            const Image exact = renderWithHeadroom(scene, 0);
            EXPECT_TRUE(sameBytes(exact, renderWithHeadroom(scene, 3))) << what;
            EXPECT_TRUE(sameBytes(exact, renderWithHeadroom(scene, 16))) << what;
            // The noise volume's points reach the image (else equality proves nothing).
            Scene flat = scene;
            flat.volumes[0].transfer.points[2].rgba = glm::dvec4(0.0);
            EXPECT_FALSE(sameBytes(exact, renderWithHeadroom(flat, 0))) << what;
        }
}

// Points added and removed edit by edit: each frame the bytes of a fresh
// renderer of the edited scene, and no medium program built until a function
// outgrows its spare points (then one set, for the new capacity; removing
// points builds nothing).
TEST(TransferCapacity, PointsAddedWithinTheCapacityBuildNoShader) {
    for (bool preintegrated : {false, true}) {
        Scene scene = noiseScene();
        scene.render.preintegration = preintegrated;
        render(scene);  // makes the shared context current
        SlabRenderer renderer;
        renderer.setTransferHeadroom(2);  // capacities 6 and 4
        renderer.setScene(scene);
        renderer.render(scene);
        ASSERT_EQ(renderer.stats().mediumProgramsBuilt, 1);
        Image first;
        renderer.readImage(first);

        auto& points = scene.volumes[0].transfer.points;
        ChangeReport changes;
        changes.addObject(scene.volumes[0].id, Change::TransferFunction);
        struct Step {
            std::string name;
            int pointsAfter;
            int builtAfter;  // medium program sets built so far
        };
        // Add at the middle, or remove the second point.
        const Step steps[] = {{"add a fifth point", 5, 1},  {"add a sixth", 6, 1},  {"remove one", 5, 1},
                              {"add it again", 6, 1},       {"a seventh: past 6", 7, 2},
                              {"down to three", 3, 2},      {"up to nine again", 9, 2},
                              {"a tenth: past 9", 10, 3}};
        int added = 0;
        for (const Step& step : steps) {
            while (static_cast<int>(points.size()) < step.pointsAfter) {
                // Between the second and third points, colours and opacities their own.
                ++added;
                double scalar = 0.35 + 0.25 * added / 16.0;
                auto at = std::upper_bound(points.begin(), points.end(), scalar,
                                           [](double s, const TransferPoint& p) { return s < p.scalar; });
                points.insert(at, TransferPoint{scalar, glm::dvec4(0.05 * (added % 7), 0.9, 0.1 * (added % 5),
                                                                   0.01 * (added % 6))});
            }
            while (static_cast<int>(points.size()) > step.pointsAfter) points.erase(points.begin() + 1);
            renderer.update(scene, changes);
            renderer.render(scene);
            Image kept;
            renderer.readImage(kept);
            const std::string what = step.name + (preintegrated ? ", pre-integrated" : "");
            EXPECT_EQ(renderer.stats().mediumProgramsBuilt, step.builtAfter) << what;
            EXPECT_TRUE(sameBytes(kept, render(scene))) << what;  // another capacity: the default, none
        }
        Image last;
        renderer.readImage(last);
        EXPECT_FALSE(sameBytes(first, last));  // the edits reached the image
    }
}

// The viewer asks for spare points while a transfer-function editor is on
// screen and for none after: another headroom rebuilds the programs at the
// next frame, once, and draws the same bytes.
TEST(TransferCapacity, AnotherHeadroomRebuildsTheProgramsOnce) {
    Scene scene = noiseScene();
    render(scene);  // makes the shared context current
    SlabRenderer renderer;
    renderer.setScene(scene);
    renderer.render(scene);
    ASSERT_EQ(renderer.stats().mediumProgramsBuilt, 1);
    Image before, after;
    renderer.readImage(before);
    renderer.setTransferHeadroom(kEditingTransferHeadroom);
    renderer.render(scene);
    EXPECT_EQ(renderer.stats().mediumProgramsBuilt, 2);
    renderer.readImage(after);
    EXPECT_TRUE(sameBytes(before, after));
    renderer.setTransferHeadroom(kEditingTransferHeadroom);  // the same: nothing
    auto& points = scene.volumes[0].transfer.points;
    points.insert(points.begin() + 1, TransferPoint{0.2, glm::dvec4(0.9, 0.1, 0.9, 0.05)});
    ChangeReport changes;
    changes.addObject(scene.volumes[0].id, Change::TransferFunction);
    renderer.update(scene, changes);
    renderer.render(scene);
    EXPECT_EQ(renderer.stats().mediumProgramsBuilt, 2);
    renderer.setTransferHeadroom(kDefaultTransferHeadroom);  // the editor closed
    renderer.render(scene);
    EXPECT_EQ(renderer.stats().mediumProgramsBuilt, 3);
    renderer.readImage(after);
    EXPECT_TRUE(sameBytes(after, render(scene)));
}
