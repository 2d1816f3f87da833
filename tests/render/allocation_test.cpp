// A steady-state frame allocates nothing: every per-frame array keeps its
// capacity. Counts global operator new; the GL driver's own mallocs are C and
// not counted, so this measures Dovetail's code alone.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "render/gl_context.h"
#include "render/slab_renderer.h"
#include "scene/procedural.h"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t size) {
    ++allocations;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace dovetail;

TEST(SteadyState, AFrameAllocatesNothing) {
    std::unique_ptr<GLContext> context = createContext("osmesa");
    Scene scene;
    Volume volume;
    ProceduralVolume d;
    d.shape = VolumeShape::Noise;
    d.dims = glm::ivec3(32);
    generateVolume(d, volume);
    volume.transfer.points = {{0.0, {0, 0, 0, 0}}, {1.0, {1, 1, 1, 0.1}}};
    scene.volumes.push_back(volume);
    Mesh sphere;
    ProceduralMesh m;
    m.shape = MeshShape::Sphere;
    generateMesh(m, sphere);
    sphere.color = {1, 0, 0, 0.5};
    sphere.transform[3] = glm::dvec4(16, 16, 16, 1);
    scene.meshes.push_back(sphere);
    scene.camera.eye = {16, 16, 100};
    scene.camera.center = {16, 16, 16};
    scene.render.width = scene.render.height = 64;
    scene.render.slices = 64;

    // Every intra-slab order: the bsp trees are built on the first frame and
    // only walked afterwards.
    for (IntraSlabOrder order : {IntraSlabOrder::None, IntraSlabOrder::Bsp, IntraSlabOrder::Adaptive,
                                 IntraSlabOrder::PerPixel}) {
        scene.render.intraSlabOrder = order;
        SlabRenderer renderer;
        renderer.setScene(scene);
        // A moving camera re-buckets every frame. The first pass along the path
        // may grow the arrays; the second, along the same path, must not.
        const double path[] = {16.0, 40.0, -20.0, 16.0};
        for (double x : path) {
            scene.camera.eye.x = x;
            renderer.render(scene);
        }
        long before = allocations.load();
        for (double x : path) {
            scene.camera.eye.x = x;
            renderer.render(scene);
        }
        EXPECT_EQ(allocations.load() - before, 0) << intraSlabOrderName(order);
        EXPECT_GT(renderer.stats().trianglesDrawn, 0u) << intraSlabOrderName(order);
    }
}
