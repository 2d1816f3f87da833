// Clearance per update while a mesh is dragged: the cranial plate (about 4k
// triangles) moved each iteration and measured to a skull-like shell volume
// (voxels >= T; its distance transform built once, before timing) and to a
// sphere mesh (its BVH built once). The issue asks under 5 ms per update.
// Also the distance transform itself, once per volume and threshold.
#include <benchmark/benchmark.h>

#include <glm/gtc/matrix_transform.hpp>

#include "planning/clearance.h"
#include "scene/procedural.h"
#include "scene/sample_meshes.h"

using namespace dovetail;

namespace {

// A shell of bone 70 to 75 mm from the centre of a 160 mm cube at 1 mm.
Volume skull() {
    Volume volume;
    volume.id = 1;
    volume.name = "skull";
    generateVolume({.shape = VolumeShape::Shell, .dims = glm::ivec3(160), .spacing = glm::dvec3(1.0), .value = 1.0,
                    .radius = 75.0, .thickness = 5.0},
                   volume);
    return volume;
}

// The plate's sphere 3 mm below the shell's centre: its outer surface 3 mm
// inside the bone at the top, more to the sides.
Mesh plate() {
    Mesh mesh = cranialPlate();
    mesh.id = 2;
    mesh.transform = glm::translate(glm::dmat4(1.0), glm::dvec3(80.0, 80.0, 80.0 + 70.0 - 3.0));
    return mesh;
}

void moveALittle(Mesh& mesh, int64_t iteration) {
    double step = (iteration % 2 ? -0.1 : 0.1);
    mesh.transform = glm::translate(glm::dmat4(1.0), glm::dvec3(step, 0.0, 0.0)) * mesh.transform;
}

void BM_ClearanceToVolumeUpdate(benchmark::State& state) {
    Volume volume = skull();
    Mesh mesh = plate();
    ClearanceCache cache;
    cache.toVolume(mesh, volume, 0.5, {});  // the distance transform and the samples, once
    int64_t iteration = 0;
    double minimum = 0;
    for (auto _ : state) {
        moveALittle(mesh, iteration++);
        ClearanceResult result = cache.toVolume(mesh, volume, 0.5, {});
        minimum = result.minimum;
        benchmark::DoNotOptimize(result);
    }
    state.counters["triangles"] = static_cast<double>(mesh.triangleCount());
    state.counters["minimum_mm"] = minimum;
}
BENCHMARK(BM_ClearanceToVolumeUpdate)->Unit(benchmark::kMillisecond);

void BM_ClearanceToMeshUpdate(benchmark::State& state) {
    Mesh mesh = plate();
    Mesh sphere;
    sphere.id = 3;
    generateMesh({.shape = MeshShape::Sphere, .radius = 60.0, .segments = 64, .rings = 32}, sphere);
    sphere.transform = glm::translate(glm::dmat4(1.0), glm::dvec3(80.0));
    ClearanceCache cache;
    cache.toMesh(mesh, sphere, {});
    int64_t iteration = 0;
    for (auto _ : state) {
        moveALittle(mesh, iteration++);
        benchmark::DoNotOptimize(cache.toMesh(mesh, sphere, {}));
    }
    state.counters["triangles"] = static_cast<double>(mesh.triangleCount());
    state.counters["structure_triangles"] = static_cast<double>(sphere.triangleCount());
}
BENCHMARK(BM_ClearanceToMeshUpdate)->Unit(benchmark::kMillisecond);

void BM_DistanceTransformOfTheVolume(benchmark::State& state) {
    Volume volume = skull();
    for (auto _ : state) benchmark::DoNotOptimize(VolumeDistanceField(volume, 0.5));
    state.counters["voxels"] = static_cast<double>(volume.voxels.count());
}
BENCHMARK(BM_DistanceTransformOfTheVolume)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
