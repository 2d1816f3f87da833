// The bsp order against triangle count and scene: building a tree, walking it
// from an eye and bucketing the ordered pieces (100 slices), and what the
// forest costs per frame when meshes move (rigidly alone, or relative to one
// another inside a group). Triangle counts: small random triangles, about the
// size of an implant mesh's, in a 200 mm cube (1k to 1M), and the bench
// scene's interlocked sphere and torus (4k, the paper's figure).
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/gtc/matrix_transform.hpp>

#include "render/bsp_forest.h"
#include "render/bsp_tree.h"
#include "render/slab_buckets.h"
#include "scene/procedural.h"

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

// bench_paper.json's meshes: a sphere (2.9k triangles) through a torus (1.2k).
std::vector<Mesh> interlockedImplant() {
    ProceduralMesh head, ring;
    head.shape = MeshShape::Sphere;
    head.radius = 30;
    head.segments = 64;
    head.rings = 24;
    ring.shape = MeshShape::Torus;
    ring.radius = 45;
    ring.tubeRadius = 8;
    ring.segments = 48;
    ring.rings = 12;
    std::vector<Mesh> meshes(2);
    generateMesh(head, meshes[0]);
    generateMesh(ring, meshes[1]);
    meshes[0].transform = glm::translate(glm::dmat4(1.0), glm::dvec3(10, 5, 0));
    meshes[1].transform = glm::rotate(glm::dmat4(1.0), glm::radians(70.0), glm::dvec3(1, 0, 0));
    for (Mesh& mesh : meshes) mesh.color.a = 0.5f;
    return meshes;
}

std::vector<glm::dvec3> worldTriangles(const std::vector<Mesh>& meshes) {
    std::vector<glm::dvec3> world;
    for (const Mesh& mesh : meshes)
        for (const glm::dvec3& p : mesh.positions) world.push_back(glm::dvec3(mesh.transform * glm::dvec4(p, 1.0)));
    return world;
}
}  // namespace

// A closed surface of about n triangles: a sphere of radius 60 mm.
std::vector<glm::dvec3> sphereTriangles(size_t count) {
    ProceduralMesh sphere;
    sphere.shape = MeshShape::Sphere;
    sphere.radius = 60;
    sphere.rings = std::max(4, int(std::sqrt(count / 4.0)));
    sphere.segments = 2 * sphere.rings;
    Mesh mesh;
    generateMesh(sphere, mesh);
    return mesh.positions;
}

// A first build: fresh memory (a build with its working memory kept is below).
// Scattered triangles (range 1 = 0) are the hard case: nothing is convex and
// every plane cuts; a closed surface (range 1 = 1) is what meshes are.
static void bspBuild(benchmark::State& state) {
    const size_t count = static_cast<size_t>(state.range(0));
    std::vector<glm::dvec3> positions = state.range(1) ? sphereTriangles(count) : randomTriangles(count);
    BspTree tree;
    for (auto _ : state) {
        BspTree fresh;
        fresh.build(positions);
        benchmark::DoNotOptimize(fresh.triangles().data());
        state.PauseTiming();
        tree = std::move(fresh);
        state.ResumeTiming();
    }
    state.counters["triangles"] = double(positions.size() / 3);
    state.counters["growth"] = double(tree.triangles().size()) / (positions.size() / 3);
}
BENCHMARK(bspBuild)->ArgsProduct({{1000, 4000, 10000, 100000, 1000000}, {0, 1}})->Unit(benchmark::kMillisecond)
    ->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);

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
BENCHMARK(bspTraversalAndBucketing)->Arg(1000)->Arg(4000)->Arg(10000)->Arg(100000)->Arg(1000000)
    ->Unit(benchmark::kMillisecond);

// The bench scene's two meshes as one group: a first build, and the rebuild
// after one moved relative to the other (the working memory kept).
static void interlockedGroupFirstBuild(benchmark::State& state) {
    std::vector<glm::dvec3> world = worldTriangles(interlockedImplant());
    size_t pieces = 0;
    for (auto _ : state) {
        BspTree tree;
        tree.build(world);
        pieces = tree.triangles().size();
    }
    state.counters["growth"] = double(pieces) / (world.size() / 3);
}
BENCHMARK(interlockedGroupFirstBuild)->Unit(benchmark::kMillisecond);

static void interlockedGroupRebuildAfterRelativeMotion(benchmark::State& state) {
    std::vector<Mesh> meshes = interlockedImplant();
    BspForest forest;
    forest.update(meshes);
    int step = 0;
    for (auto _ : state) {
        meshes[0].transform = glm::translate(glm::dmat4(1.0), glm::dvec3(10 + 0.01 * (++step % 50), 5, 0));
        BspForestUpdate update = forest.update(meshes);
        if (update.groupTreesBuilt != 1) state.SkipWithError("expected one group rebuilt");
    }
    state.counters["pieces"] = double(forest.pieceCount());
}
BENCHMARK(interlockedGroupRebuildAfterRelativeMotion)->Unit(benchmark::kMillisecond);

// Moving a lone mesh (and the group as a whole): nothing is rebuilt, the
// update only finds the boxes and the separating planes again.
static void forestUpdateUnderRigidMotion(benchmark::State& state) {
    std::vector<Mesh> meshes = interlockedImplant();
    Mesh apart = meshes[0];
    apart.transform = glm::translate(glm::dmat4(1.0), glm::dvec3(200, 0, 0));
    meshes.push_back(apart);
    BspForest forest;
    forest.update(meshes);
    int step = 0;
    for (auto _ : state) {
        glm::dmat4 carry = glm::rotate(glm::dmat4(1.0), 0.01 * (++step % 50), glm::dvec3(0, 0, 1));
        meshes[2].transform = glm::translate(glm::dmat4(1.0), glm::dvec3(200, 0.1 * (step % 50), 0));
        meshes[0].transform = carry * glm::translate(glm::dmat4(1.0), glm::dvec3(10, 5, 0));
        meshes[1].transform = carry * glm::rotate(glm::dmat4(1.0), glm::radians(70.0), glm::dvec3(1, 0, 0));
        BspForestUpdate update = forest.update(meshes);
        if (update.meshTreesBuilt + update.groupTreesBuilt != 0) state.SkipWithError("rigid motion rebuilt a tree");
    }
    state.counters["groups"] = double(forest.groupCount());
}
BENCHMARK(forestUpdateUnderRigidMotion)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
