#!/usr/bin/env bash
# The four sample sessions replayed with their per-frame figures and plots
# (the paper's Fig. 11 and 12: frame time, triangles drawn, bucketing / sort
# time per frame), for docs/performance.md's "four sequences" section.
#   bench/session_figures.sh [OUT_DIR]     (default out/sessions)
# FPS, SIZE, SLICES: sample rate, image size, slices (the scenes' own otherwise).
set -euo pipefail
cd "$(dirname "$0")/.."
DOVETAIL=build/app/dovetail
OUT=${1:-out/sessions}
FPS=${FPS:-10}
SIZE=${SIZE:-256}
SLICES=${SLICES:-}
mkdir -p "$OUT"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
for name in prosthesis_fit scalpel_rehearsal fly_through liquid_in_glass; do
  rm -rf "${OUT:?}/$name"
  options=(--fps "$FPS" --width "$SIZE" --height "$SIZE")
  [ -n "$SLICES" ] && options+=(--slices "$SLICES")
  "$DOVETAIL" replay "sample_data/sessions/$name.jsonl" -o "$OUT/$name" "${options[@]}" \
    --stats "$OUT/$name.csv" --plot "$OUT/$name.png"
  # One line per sequence: medians over its frames (python3's csv, no scraping of printed text).
  python3 - "$OUT/$name.csv" "$name" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
def med(key): return statistics.median(float(r[key]) for r in rows)
print(f"{sys.argv[2]}: {len(rows)} frames, frame {med('frame_ms'):.1f} ms (median), "
      f"bucketing {med('bucketing_ms'):.2f} ms, drawing {med('drawing_ms'):.1f} ms, "
      f"triangles drawn {med('triangles_drawn'):.0f} (ratio {med('drawn_ratio'):.2f}), "
      f"bsp build {med('bsp_build_ms'):.2f} ms")
PY
done
echo "plots and CSVs in $OUT/"
