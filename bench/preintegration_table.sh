#!/usr/bin/env bash
# The pre-integration table of docs/accuracy.md: on each clinical scene, the
# error against the exact reference at 32 to 512 slices with
# render.preintegration off (the scene as written) and on with each of
# SUBSTEPS ramps per share (render.preintegration_substeps; a copy of the
# scene beside it, so its relative paths hold), storage order, MSAA off. The
# exact reference is traced once per scene, by the first sweep, and handed to
# the others (--reference-image). Prints one markdown row per setting.
set -euo pipefail
cd "$(dirname "$0")/.."
DOVETAIL=${DOVETAIL:-build/app/dovetail}
SCENES=${SCENES:-"sample_data/scenes/prosthesis_fit.json sample_data/scenes/scalpel_rehearsal.json"}
SLICES=${SLICES:-32,64,128,256,512}
SIZE=${SIZE:-256}
FRAMES=${FRAMES:-3}
SUBSTEPS=${SUBSTEPS:-"1 2 4 8"}
work=$(mktemp -d)
copies=()
trap 'rm -rf "$work" "${copies[@]}"' EXIT

echo "| scene | slices | pre-integration | GL ms | max vs exact (/255) | RMSE vs exact | > 1/255 | > 4/255 |"
echo "|---|---|---|---|---|---|---|---|"
for scene in $SCENES; do
  name=$(basename "$scene" .json)
  mkdir -p "$work/$name"
  "$DOVETAIL" sweep "$scene" --size "$SIZE" --msaa 1 --order none --slices "$SLICES" --frames "$FRAMES" --warmup 1 \
    --images "$work/$name" --json "$work/${name}_off.json" >/dev/null
  results=("off=$work/${name}_off.json")
  for k in $SUBSTEPS; do
    copy="$(dirname "$scene")/$name.preintegrated$k.json"
    copies+=("$copy")
    python3 - "$scene" "$copy" "$k" <<'PY'
import json, sys
scene = json.load(open(sys.argv[1]))
scene.setdefault("render", {}).update(preintegration=True, preintegration_substeps=int(sys.argv[3]))
json.dump(scene, open(sys.argv[2], "w"), indent=1)
PY
    "$DOVETAIL" sweep "$copy" --size "$SIZE" --msaa 1 --order none --slices "$SLICES" --frames "$FRAMES" --warmup 1 \
      --reference-image "$work/$name/reference_exact_${SIZE}x${SIZE}.pfm" --json "$work/${name}_$k.json" >/dev/null
    results+=("$k ramps=$work/${name}_$k.json")
  done
  python3 - "$name" "${results[@]}" <<'PY'
import json, sys
name = sys.argv[1]
labelled = [argument.split("=", 1) for argument in sys.argv[2:]]
rows = [(order, label, row) for order, (label, path) in enumerate(labelled) for row in json.load(open(path))]
for _, label, row in sorted(rows, key=lambda r: (r[2]["slices"], r[0])):
    print(f"| {name} | {row['slices']} | {label} | {row['median_ms']:.1f} | {row['max_error'] * 255:.2f} | "
          f"{row['rmse']:.2g} | {row['share_over_1'] * 100:.2f}% | {row['share_over_4'] * 100:.2f}% |")
PY
done
