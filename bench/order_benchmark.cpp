// The bsp order against triangle count: building the tree, walking it from an
// eye, and bucketing the ordered pieces (100 slices). Triangles: small random
// ones, about the size of an implant mesh's, in a 200 mm cube.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "render/bsp_tree.h"
#include "render/slab_buckets.h"

using namespace dovetail;

namespace {
std::vector<glm::dvec3> randomTriangles(size_t count) {
    std::mt19937 random(3);
    std::uniform_real_distribution<double> place(-100.0, 100.0), offset(-2.0, 2.0);
    std::vector<glm::dvec3> positions;
    for (size_t t = 0; t < count; ++t) {
        glm::dvec3 centre(place(random), place(random), place(random));
        for (int c = 0; c < 3; ++c) positions.push_back(centre + glm::dvec3(offset(random), offset(random), offset(random)));
    }
    return positions;
}
}  // namespace

static void bspBuild(benchmark::State& state) {
    std::vector<glm::dvec3> positions = randomTriangles(static_cast<size_t>(state.range(0)));
    BspTree tree;
    for (auto _ : state) tree.build(positions);
    state.counters["growth"] = double(tree.triangles().size()) / state.range(0);
}
BENCHMARK(bspBuild)->Arg(1000)->Arg(4000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

static void bspTraversalAndBucketing(benchmark::State& state) {
    std::vector<glm::dvec3> positions = randomTriangles(static_cast<size_t>(state.range(0)));
    BspTree tree;
    tree.build(positions);
    glm::dvec3 eye(0.0, 0.0, 400.0);
    SlabLayout layout;
    layout.rebuild(300.0, 500.0, 100);
    std::vector<float> depths;
    for (const BspTriangle& t : tree.triangles())
        for (const glm::dvec3& p : t.position) depths.push_back(static_cast<float>(eye.z - p.z));
    std::vector<uint32_t> order;
    SlabBuckets buckets;
    for (auto _ : state) {
        tree.backToFront(eye, order);
        buckets.build(layout, depths, order, 1e-3);
        benchmark::DoNotOptimize(buckets.entries().data());
    }
    state.counters["pieces"] = double(tree.triangles().size());
}
BENCHMARK(bspTraversalAndBucketing)->Arg(1000)->Arg(4000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
