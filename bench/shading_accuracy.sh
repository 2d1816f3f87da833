#!/usr/bin/env bash
# Shaded volumes against the exact reference (docs/accuracy.md): on the two
# shaded clinical scenes, the error of GL at SLICES slices against the exact
# reference with the same shading (storage order, MSAA off, SIZE pixels
# square), and the exact reference's own convergence: traced at the default
# step fraction (1/8 voxel) and at half of it, compared. Prints markdown rows.
set -euo pipefail
cd "$(dirname "$0")/.."
DOVETAIL=${DOVETAIL:-build/app/dovetail}
SCENES=${SCENES:-"sample_data/scenes/prosthesis_fit_shaded.json sample_data/scenes/scalpel_rehearsal_shaded.json"}
SLICES=${SLICES:-64,128,256,512}
SIZE=${SIZE:-256}
FRAMES=${FRAMES:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "| scene | slices | GL ms | max vs exact (/255) | RMSE vs exact | > 1/255 | > 4/255 |"
echo "|---|---|---|---|---|---|---|"
for scene in $SCENES; do
  name=$(basename "$scene" .json)
  mkdir -p "$work/$name"
  "$DOVETAIL" sweep "$scene" --size "$SIZE" --msaa 1 --order none --slices "$SLICES" --frames "$FRAMES" --warmup 1 \
    --images "$work/$name" --json "$work/$name.json" >/dev/null
  python3 - "$name" "$work/$name.json" <<'PY'
import json, sys
for row in json.load(open(sys.argv[2])):
    print(f"| {sys.argv[1]} | {row['slices']} | {row['median_ms']:.1f} | {row['max_error'] * 255:.2f} | "
          f"{row['rmse']:.2g} | {row['share_over_1'] * 100:.2f}% | {row['share_over_4'] * 100:.2f}% |")
PY
done
echo
echo "The exact reference at step fraction 1/16 against 1/8 (the default):"
for scene in $SCENES; do
  name=$(basename "$scene" .json)
  "$DOVETAIL" render "$scene" --width "$SIZE" --height "$SIZE" --msaa 1 --reference exact --step-fraction 0.0625 \
    -o "$work/$name.fine.pfm" >/dev/null
  echo "- $name: $("$DOVETAIL" compare "$work/$name/reference_exact_${SIZE}x${SIZE}.pfm" "$work/$name.fine.pfm" --json)"
done
