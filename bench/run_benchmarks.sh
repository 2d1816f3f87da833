#!/usr/bin/env bash
# Regenerates the figures of docs/performance.md: `./run bench`.
# Each setting is run RUNS times (20 timed frames each, after 3 warm-up
# frames); the table gives the median over runs of each run's median.
set -euo pipefail
cd "$(dirname "$0")/.."
DOVETAIL=build/app/dovetail
SCENE=sample_data/scenes/bench_paper.json
RUNS=${RUNS:-5}

median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

setting() {  # label, extra arguments
  local label=$1; shift
  local frames=() drawing=() bucketing=()
  for _ in $(seq "$RUNS"); do
    out=$("$DOVETAIL" render "$SCENE" --bench 20 "$@")
    frames+=("$(sed -n 's/^frame: median \([0-9.]*\) ms.*/\1/p' <<<"$out")")
    bucketing+=("$(sed -n 's/^stages (median ms): bucketing \([0-9.]*\),.*/\1/p' <<<"$out")")
    drawing+=("$(sed -n 's/.*drawing \([0-9.]*\)$/\1/p' <<<"$out")")
    ratio=$(sed -n 's/.*ratio \([0-9.]*\)).*/\1/p' <<<"$out")
  done
  f=$(printf '%s\n' "${frames[@]}" | median)
  b=$(printf '%s\n' "${bucketing[@]}" | median)
  d=$(printf '%s\n' "${drawing[@]}" | median)
  printf '| %s | %s | %.1f | %s | %s | %s |\n' "$label" "$f" "$(awk "BEGIN {print 1000 / $f}")" "$b" "$d" "$ratio"
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "renderer: $("$DOVETAIL" render "$SCENE" --bench 1 --verbose 2>&1 >/dev/null | sed 's/.*GL_RENDERER //')"
echo
echo "| setting | frame ms | frames/s | bucketing ms | drawing ms | drawn / scene triangles |"
echo "|---|---|---|---|---|---|"
setting "300x300, 100 slices, MSAA off (paper)" --width 300 --height 300 --slices 100 --msaa 1
setting "the same, slab correction off" --width 300 --height 300 --slices 100 --msaa 1 --attenuation-correction off
setting "the same, order bsp" --width 300 --height 300 --slices 100 --msaa 1 --order bsp
setting "the same, order adaptive" --width 300 --height 300 --slices 100 --msaa 1 --order adaptive
setting "the same, order per-pixel" --width 300 --height 300 --slices 100 --msaa 1 --order per-pixel
setting "300x300, 100 slices, MSAA 4" --width 300 --height 300 --slices 100 --msaa 4
setting "512x512, 256 slices, MSAA off" --width 512 --height 512 --slices 256 --msaa 1
echo
stats=$(mktemp)
"$DOVETAIL" render "$SCENE" --width 300 --height 300 --slices 100 --order bsp --stats "$stats" >/dev/null
echo "bsp, first frame of one run (the tree is built on it): $(tr -d ' \n' < "$stats" | grep -oE '"(bsp_build_ms|bsp_trees_built|bsp_groups|bsp_traversal_ms|bucketing_ms|translucent_triangles|triangles_after_split)":[0-9.e+-]*' | tr '\n' ' ')"
rm -f "$stats"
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
