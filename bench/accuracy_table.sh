#!/usr/bin/env bash
# Regenerates the table of docs/accuracy.md: `./run accuracy`.
# Every hard case of tests/scenes/ (and the sample scenes), every GL order and
# slab correction, against both references: max error in 1/255, RMSE, share of
# pixels over 1/255. Two `dovetail sweep --json` runs per scene (one per
# reference, each traced once), joined by bench/sweep_tables.py.
# GL ms: the median of FRAMES frames after one warm-up frame (which builds any
# bsp tree), from the run against exact. The references are traced at the
# scene's MSAA (--reference-msaa same), per sample, as render --error-vs does.
set -euo pipefail
cd "$(dirname "$0")/.."
DOVETAIL=build/app/dovetail
ORDERS=${ORDERS:-none,bsp,adaptive,per-pixel}
CORRECTIONS=${CORRECTIONS:-off,on}
SCENES=${SCENES:-"tests/scenes/*.json sample_data/scenes/quad_in_gel.json"}
EXTRA=${EXTRA:-}  # more sweep options for every scene, e.g. "--size 256 --msaa 1"
FRAMES=${FRAMES:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for scene in $SCENES; do
  name=$(basename "$scene" .json)
  for reference in slab exact; do
    # shellcheck disable=SC2086  # EXTRA is a list of options
    "$DOVETAIL" sweep "$scene" --order "$ORDERS" --attenuation-correction "$CORRECTIONS" --reference "$reference" \
      --reference-msaa same --frames "$FRAMES" --warmup 1 $EXTRA --json "$work/${name}_$reference.json" >/dev/null
  done
done
header=yes
for scene in $SCENES; do
  name=$(basename "$scene" .json)
  python3 bench/sweep_tables.py accuracy --slab "$work/${name}_slab.json" --exact "$work/${name}_exact.json" \
    | if [ "$header" = yes ]; then cat; else tail -n +3; fi
  header=no
done
