// One click in the viewer's pick mode (ui/pick_mode.h) on the head CT with
// the cranial plate (sample_data/scenes/prosthesis_fit.json, 512 x 512 view):
// the picker built for the scene as it is (the meshes' world BVH, the
// volumes' integration) and one ray cast through the plate's centre pixel,
// for a landmark's two sides (the bone under the plate with the meshes
// looked through; the plate alone) and for a measurement (whatever is
// nearest). A click should take well under a frame (seconds on llvmpipe at
// full quality, 60 ms while dragging).
#include <cstdlib>
#include <string>

#include <benchmark/benchmark.h>

#include "io/scene_file.h"
#include "planning/picking.h"
#include "scene/view_ray.h"

using namespace dovetail;

namespace {

const Scene& scene() {
    static const Scene loaded = [] {
        const char* source = std::getenv("DOVETAIL_SOURCE");
        return loadSceneFile(std::string(source ? source : DOVETAIL_SOURCE_DIR) + "/sample_data/scenes/prosthesis_fit.json");
    }();
    return loaded;
}

void click(benchmark::State& state, PickOptions options) {
    const Scene& planned = scene();
    const glm::dvec3 plate(planned.meshes.at(0).transform[3]);
    const glm::dvec2 pixel = projectToPixel(planned.camera, 512, 512, plate).pixel;
    const Ray ray = pixelRay(planned.camera, 512, 512, pixel.x, pixel.y);
    PickedKind kind = PickedKind::Nothing;
    for (auto _ : state) {
        const Pick pick = ScenePicker(planned, options).pick(ray);
        kind = pick.kind;
        benchmark::DoNotOptimize(pick);
    }
    if (kind == PickedKind::Nothing) state.SkipWithError("the ray through the plate's centre picked nothing");
    state.SetLabel(kind == PickedKind::Mesh ? "picked the plate" : "picked the volume");
}

void BM_LandmarkOnThePatient(benchmark::State& state) {
    PickOptions options;
    options.meshes = false;
    click(state, options);
}
void BM_LandmarkOnThePlate(benchmark::State& state) {
    PickOptions options;
    options.volumes = false;
    options.onlyMesh = scene().meshes.at(0).id;
    click(state, options);
}
void BM_MeasurementPoint(benchmark::State& state) { click(state, PickOptions{}); }

}  // namespace

BENCHMARK(BM_LandmarkOnThePatient)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LandmarkOnThePlate)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeasurementPoint)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
