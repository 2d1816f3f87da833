#!/usr/bin/env bash
# Shaded against unshaded frame time on the two clinical scenes (head CT with
# the cranial plate, prosthesis_fit; MRI with the scalpel, scalpel_rehearsal),
# at 300x300: RUNS runs, each rendering the four scenes in turn (so a slow
# spell of the shared machine falls on all of them), FRAMES timed frames each
# after 3 warm-up frames (`dovetail sweep --json`). Prints per scene the median
# over runs of each run's median frame time and the ratio of the medians.
# SLICES and MSAA: the setting (default the scenes' own slices, MSAA 1).
set -euo pipefail
cd "$(dirname "$0")/.."
DOVETAIL=build/app/dovetail
RUNS=${RUNS:-5}
FRAMES=${FRAMES:-10}
MSAA=${MSAA:-1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for run in $(seq "$RUNS"); do
  for scene in prosthesis_fit prosthesis_fit_shaded scalpel_rehearsal scalpel_rehearsal_shaded; do
    slices=${SLICES:-$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["render"].get("slices", 128))' \
      "sample_data/scenes/$scene.json")}
    "$DOVETAIL" sweep "sample_data/scenes/$scene.json" --size 300 --slices "$slices" --msaa "$MSAA" --order none \
      --frames "$FRAMES" --json "$work/${scene}_$run.json" >/dev/null
  done
done
python3 - "$work" "$RUNS" <<'PY'
import json, statistics, sys
work, runs = sys.argv[1], int(sys.argv[2])
def medians(scene):
    return [json.load(open(f"{work}/{scene}_{run}.json"))[0]["median_ms"] for run in range(1, runs + 1)]
print(f"| scene (300x300, median of {runs} runs) | unshaded ms | shaded ms | shaded / unshaded | runs' ratios |")
print("|---|---|---|---|---|")
for scene in ("prosthesis_fit", "scalpel_rehearsal"):
    plain, shaded = medians(scene), medians(scene + "_shaded")
    ratios = ", ".join(f"{s / p:.2f}" for p, s in zip(plain, shaded))
    print(f"| {scene} | {statistics.median(plain):.1f} | {statistics.median(shaded):.1f} | "
          f"{statistics.median(shaded) / statistics.median(plain):.2f} | {ratios} |")
PY
