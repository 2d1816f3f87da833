#!/usr/bin/env bash
# Regenerates the table of docs/accuracy.md: `./run accuracy`.
# Every hard case of tests/scenes/ (and the sample scenes), every GL order,
# against both references: max error in 1/255, RMSE, share of pixels over 1/255.
set -euo pipefail
cd "$(dirname "$0")/.."
DOVETAIL=build/app/dovetail
MODES=${MODES:-"none:off none:on bsp:off bsp:on adaptive:off adaptive:on per-pixel:off per-pixel:on"}  # order : correction
SCENES=${SCENES:-"tests/scenes/*.json sample_data/scenes/quad_in_gel.json"}
EXTRA=${EXTRA:-}  # more render options for every row, e.g. "--width 256 --height 256 --msaa 1"

field() { sed -n "s/.*\"$1\": \([0-9.e+-]*\).*/\1/p"; }

echo "| case | order, correction | GL ms | max vs slab (/255) | RMSE vs slab | > 1/255 vs slab | max vs exact (/255) | RMSE vs exact | > 1/255 vs exact |"
echo "|---|---|---|---|---|---|---|---|---|"
for scene in $SCENES; do
  name=$(basename "$scene" .json)
  for mode in $MODES; do
    order=${mode%%:*} correction=${mode##*:}
    row="| $name | $order, $correction"
    gl=""
    for reference in slab exact; do
      json=$("$DOVETAIL" render "$scene" --order "$order" --attenuation-correction "$correction" --error-vs "$reference" --json $EXTRA -o /tmp/dovetail_accuracy.pfm | tail -1)
      gl=$(field gl_frame_ms <<<"$json")
      max=$(field max_abs <<<"$json")
      rmse=$(field rmse <<<"$json")
      share=$(field share_over_1_255 <<<"$json")
      cells+=" | $(awk "BEGIN {printf \"%.2f\", $max * 255}") | $(awk "BEGIN {printf \"%.2g\", $rmse}") | $(awk "BEGIN {printf \"%.2f%%\", $share * 100}")"
    done
    echo "$row | $(awk "BEGIN {printf \"%.1f\", $gl}")$cells |"
    cells=""
  done
done
rm -f /tmp/dovetail_accuracy.pfm
