// Issue 10, item 2: what a transfer-function edit costs the renderer (target:
// under one frame), against one frame of the same scene. The prosthesis_fit
// sample (the head CT, 8 transfer points, the cranial plate) at 300 x 300,
// its 320 slices, one sample a pixel. A moved point updates uniforms; an
// added (or removed) point too while the function keeps within the points
// its shaders hold (transfer_capacity.h); neither uploads the volume again.
// Mesa may finish compiling a shader at its first draw, so the added point is
// also timed with its frame. The frame is timed with no spare point and with
// the editor's headroom (the spare terms' cost), and every row again pre-integrated
// (the edit rebuilds its table). CPU time is the process's, llvmpipe's
// threads included: the work, whatever else the machine runs.
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include <benchmark/benchmark.h>

#include "edit/change_report.h"
#include "io/scene_file.h"
#include "render/gl_context.h"
#include "render/slab_renderer.h"
#include "render/transfer_capacity.h"

using namespace dovetail;

namespace {

struct Fixture {
    std::unique_ptr<GLContext> context = createContext("auto");
    Scene scene;
    std::unique_ptr<SlabRenderer> renderer;
    ChangeReport transferChanged;
    Fixture() {
        const char* source = std::getenv("DOVETAIL_SOURCE");
        scene = loadSceneFile(std::string(source ? source : DOVETAIL_SOURCE_DIR) + "/sample_data/scenes/prosthesis_fit.json");
        scene.render.width = scene.render.height = 300;
        scene.render.msaa = 1;
        renderer = std::make_unique<SlabRenderer>();
        transferChanged.addObject(scene.volumes[0].id, Change::TransferFunction);
    }
    // The renderer set up for `preintegrated` and `headroom` spare points, one frame drawn.
    void prepare(bool preintegrated, int headroom) {
        scene.render.preintegration = preintegrated;
        renderer->setTransferHeadroom(headroom);
        renderer->setScene(scene);
        renderer->render(scene);
    }
};

Fixture& fixture() {
    static Fixture shared;
    return shared;
}

// The bone point (350 HU) moved up and back, a step each iteration.
void movePoint(Scene& scene, int iteration) {
    TransferPoint& bone = scene.volumes[0].transfer.points[5];
    bone.scalar = iteration % 2 ? 360.0 : 350.0;
}

// A point added between the bone points, then removed again.
void addOrRemovePoint(Scene& scene, int iteration) {
    auto& points = scene.volumes[0].transfer.points;
    if (iteration % 2 == 0) points.insert(points.begin() + 6, TransferPoint{500.0, glm::dvec4(1.0, 0.9, 0.8, 0.08)});
    else points.erase(points.begin() + 6);
}

// Arguments: pre-integrated (0 or 1), and for the frame the spare points.
void BM_UpdateAfterAPointMoved(benchmark::State& state) {
    Fixture& f = fixture();
    f.prepare(state.range(0), kEditingTransferHeadroom);
    int i = 0;
    for (auto _ : state) {
        movePoint(f.scene, i++);
        f.renderer->update(f.scene, f.transferChanged);
    }
}

void BM_UpdateAfterAPointAddedOrRemoved(benchmark::State& state) {
    Fixture& f = fixture();
    f.prepare(state.range(0), kEditingTransferHeadroom);
    const int built = f.renderer->stats().mediumProgramsBuilt;
    int i = 0;
    for (auto _ : state) {
        addOrRemovePoint(f.scene, i++);
        f.renderer->update(f.scene, f.transferChanged);
    }
    if (i % 2) addOrRemovePoint(f.scene, i);  // the scene's own points again
    f.renderer->update(f.scene, f.transferChanged);
    f.renderer->render(f.scene);
    state.counters["programs_built"] = f.renderer->stats().mediumProgramsBuilt - built;
}

void BM_UpdateAndFrameAfterAPointAddedOrRemoved(benchmark::State& state) {
    Fixture& f = fixture();
    f.prepare(state.range(0), kEditingTransferHeadroom);
    const int built = f.renderer->stats().mediumProgramsBuilt;
    int i = 0;
    for (auto _ : state) {
        addOrRemovePoint(f.scene, i++);
        f.renderer->update(f.scene, f.transferChanged);
        f.renderer->render(f.scene);  // ends with glFinish
    }
    if (i % 2) addOrRemovePoint(f.scene, i);
    f.renderer->update(f.scene, f.transferChanged);
    state.counters["programs_built"] = f.renderer->stats().mediumProgramsBuilt - built;
}

void BM_OneFrame(benchmark::State& state) {
    Fixture& f = fixture();
    f.prepare(state.range(0), static_cast<int>(state.range(1)));
    for (auto _ : state) f.renderer->render(f.scene);
    state.counters["slices"] = f.renderer->stats().slices;
}

}  // namespace

BENCHMARK(BM_UpdateAfterAPointMoved)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_UpdateAfterAPointAddedOrRemoved)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_UpdateAndFrameAfterAPointAddedOrRemoved)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_OneFrame)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({0, kEditingTransferHeadroom})
    ->Args({0, 8})
    ->Args({1, 0})
    ->Args({1, kEditingTransferHeadroom})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK_MAIN();
