#!/usr/bin/env bash
# Regenerates the figures of docs/performance.md: `./run bench`.
# Frame times come from `dovetail sweep --json` (read by bench/sweep_tables.py,
# nothing scraped from printed text): each setting is run RUNS times (FRAMES
# timed frames each, after 3 warm-up frames); the table gives the median over
# runs of each run's median, and the error against the exact reference.
# SWEEP_FRAMES, SWEEP_SIZES, SWEEP_SLICES: the speed-against-error sweep's
# timed frames per setting, image sizes and slice counts.
set -euo pipefail
cd "$(dirname "$0")/.."
DOVETAIL=build/app/dovetail
SCENE=sample_data/scenes/bench_paper.json
RUNS=${RUNS:-5}
FRAMES=${FRAMES:-20}
SWEEP_FRAMES=${SWEEP_FRAMES:-10}
SWEEP_SIZES=${SWEEP_SIZES:-300,512}
SWEEP_SLICES=${SWEEP_SLICES:-32,64,128,256}
FIGURE=${FIGURE:-docs/sweep_bench_paper.png}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

stats=$work/stats.json
"$DOVETAIL" render "$SCENE" --width 300 --height 300 --slices 100 --order bsp -o "$work/bsp.pfm" --stats "$stats" \
  >/dev/null
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "renderer: $(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["gl_renderer"])' "$stats")"
echo
# The runs interleave the settings, so a slow hour of the shared machine
# falls on all of them.
for run in $(seq "$RUNS"); do
  "$DOVETAIL" sweep "$SCENE" --size 300 --slices 100 --msaa 1 --order none,bsp,adaptive,per-pixel \
    --attenuation-correction on,off --frames "$FRAMES" --json "$work/paper_$run.json" >/dev/null
  "$DOVETAIL" sweep "$SCENE" --size 300 --slices 100 --msaa 4 --order none \
    --frames "$FRAMES" --json "$work/msaa_$run.json" >/dev/null
  "$DOVETAIL" sweep "$SCENE" --size 512 --slices 256 --msaa 1 --order none \
    --frames "$FRAMES" --json "$work/large_$run.json" >/dev/null
done
python3 bench/sweep_tables.py frames "$work"/paper_*.json "$work"/msaa_*.json "$work"/large_*.json
echo
echo "bsp, first frame of one run (the tree is built on it): $(python3 -c '
import json, sys
stats = json.load(open(sys.argv[1]))
names = ("bsp_build_ms", "bsp_trees_built", "bsp_groups", "bsp_traversal_ms", "bucketing_ms",
         "translucent_triangles", "triangles_after_split")
print(", ".join(f"{name} {stats[name]:.4g}" for name in names))' "$stats")"
echo
# Speed against error: every order and MSAA over slice counts at two sizes,
# one run, the Pareto front marked; the plot is the figure of the section.
"$DOVETAIL" sweep "$SCENE" --size "$SWEEP_SIZES" --slices "$SWEEP_SLICES" --msaa 1,4 --order none,bsp,adaptive,per-pixel \
  --frames "$SWEEP_FRAMES" --json "$work/sweep.json" --plot "$FIGURE" >/dev/null 2>&1
python3 bench/sweep_tables.py front "$work/sweep.json"
echo "plot: $FIGURE"
echo
build/bench/bucketing_benchmark --benchmark_repetitions="$RUNS" --benchmark_report_aggregates_only=true \
  2>/dev/null | grep -E "_median"
build/bench/order_benchmark --benchmark_repetitions="$RUNS" --benchmark_report_aggregates_only=true \
  2>/dev/null | grep -E "_median"
echo
# Volume loading: the 108-slice head CT, the MRI, and a generated 512-slice
# 512x512 DICOM series (names out of order, so it is sorted by position).
series=$(mktemp -d)
build/bench/volume_load_benchmark sample_data/generated/Cranium.inv3 sample_data/generated/ch2.nii.gz \
  --make-series "$series/series" 512
rm -rf "$series"
echo
# Every order against triangle count (the bench scene tessellated finer).
bench/order_scaling.sh
