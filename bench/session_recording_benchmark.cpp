// Recording cost per event: a mesh pose executed through the Document with a
// SessionRecorder listening (the JSON form written and flushed to a file),
// against the same execute with nobody listening. The issue asks under
// 0.1 ms per event in the viewer.
#include <filesystem>
#include <fstream>
#include <memory>

#include <unistd.h>

#include <benchmark/benchmark.h>

#include "edit/document.h"
#include "edit/scene_commands.h"
#include "edit/session_recorder.h"
#include "io/scene_file.h"
#include "scene/transform.h"

using namespace dovetail;
namespace fs = std::filesystem;

namespace {

const char* const kScene = R"({
  "volumes": [{"name": "ct", "procedural": {"kind": "box", "dims": [4, 4, 4]},
               "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]]}}],
  "meshes": [{"name": "plate", "procedural": {"kind": "box", "size": [4, 3, 1]}, "color": [1, 0.5, 0.25, 0.5]}],
  "camera": {"eye": [0, 0, 50], "center": [0, 0, 0]}
})";

fs::path scratch() {
    fs::path folder = fs::temp_directory_path() / ("dovetail_recording_bench_" + std::to_string(::getpid()));
    fs::create_directories(folder);
    std::ofstream(folder / "scene.json") << kScene;
    return folder;
}

// Each iteration a new pose (never a no-op), outside a gesture (each its own undo step).
void movePlate(benchmark::State& state, bool recording) {
    fs::path folder = scratch();
    Document document(loadSceneFile((folder / "scene.json").string()));
    ObjectId plate = document.scene().meshes[0].id;
    std::unique_ptr<SessionRecorder> recorder;
    if (recording)
        recorder = std::make_unique<SessionRecorder>(document, (folder / "s.jsonl").string(),
                                                     (folder / "scene.json").string());
    double x = 0.0;
    for (auto _ : state) {
        x += 1.0 / 3.0;
        document.execute(std::make_unique<SetMeshPose>(plate, composeTransform({x, -x / 7, 1}, {x, 5, 0}, {1, 1, 1})));
    }
    state.SetItemsProcessed(state.iterations());
    recorder.reset();
    fs::remove_all(folder);
}

void executeOnly(benchmark::State& state) { movePlate(state, false); }
void executeAndRecord(benchmark::State& state) { movePlate(state, true); }

}  // namespace

BENCHMARK(executeOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(executeAndRecord)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
