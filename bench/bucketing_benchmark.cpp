// Bucketing time against triangle count: random small triangles (the size of
// an implant mesh's, about 1.5 slabs deep) in a volume cut into 100 slices.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "render/slab_buckets.h"

using namespace dovetail;

static void bucketTriangles(benchmark::State& state) {
    const size_t triangles = static_cast<size_t>(state.range(0));
    SlabLayout layout;
    layout.rebuild(100.0, 300.0, 100);
    std::mt19937 random(1);
    std::uniform_real_distribution<float> depth(90.0f, 310.0f), offset(0.0f, 3.0f);
    std::vector<float> depths;
    for (size_t t = 0; t < triangles; ++t) {
        float base = depth(random);
        depths.insert(depths.end(), {base, base + offset(random), base + offset(random)});
    }
    SlabBuckets buckets;
    buckets.build(layout, depths, {}, 1e-3);  // steady state: storage already sized
    for (auto _ : state) {
        buckets.build(layout, depths, {}, 1e-3);
        benchmark::DoNotOptimize(buckets.entries().data());
    }
    state.counters["drawn_ratio"] = double(buckets.totalEntries()) / triangles;
    state.counters["ns_per_triangle"] =
        benchmark::Counter(double(triangles), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(bucketTriangles)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
