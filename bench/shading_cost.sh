#!/usr/bin/env bash
# Shaded against unshaded frame time on the two clinical scenes (head CT with
# the cranial plate, prosthesis_fit; MRI with the scalpel, scalpel_rehearsal),
# at 300x300: RUNS runs, each rendering the four scenes in turn (so a slow
# spell of the shared machine falls on all of them), FRAMES timed frames each
# after 3 warm-up frames (`dovetail sweep --json`). Prints per scene the median
# over runs of each run's median frame time and the ratio of the medians.
# SLICES and MSAA: the setting (default the scenes' own slices, MSAA 1).
# BUILDS: build folders whose dovetail to time, alternated within each run
# (default build; e.g. "build ../other/build" for a change against its
# baseline, measured in one run). The error columns are not what this
# measures: each scene's exact reference is traced once, by the first build,
# and given to every sweep (--reference-image).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILDS=${BUILDS:-build}
RUNS=${RUNS:-5}
FRAMES=${FRAMES:-10}
MSAA=${MSAA:-1}
SCENES="prosthesis_fit prosthesis_fit_shaded scalpel_rehearsal scalpel_rehearsal_shaded"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
first=${BUILDS%% *}
for scene in $SCENES; do
  "$first/app/dovetail" render "sample_data/scenes/$scene.json" --width 300 --height 300 --msaa 1 --reference exact \
    -o "$work/$scene.reference.pfm" >/dev/null
done
for run in $(seq "$RUNS"); do
  for build in $BUILDS; do
    tag=$(echo "$build" | tr '/.' '__')
    for scene in $SCENES; do
      slices=${SLICES:-$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["render"].get("slices", 128))' \
        "sample_data/scenes/$scene.json")}
      "$build/app/dovetail" sweep "sample_data/scenes/$scene.json" --size 300 --slices "$slices" --msaa "$MSAA" --order none \
        --frames "$FRAMES" --reference-image "$work/$scene.reference.pfm" --json "$work/${tag}_${scene}_$run.json" >/dev/null
    done
  done
done
python3 - "$work" "$RUNS" $BUILDS <<'PY'
import json, statistics, sys
work, runs, builds = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
def medians(tag, scene):
    return [json.load(open(f"{work}/{tag}_{scene}_{run}.json"))[0]["median_ms"] for run in range(1, runs + 1)]
print(f"| build | scene (300x300, median of {runs} runs) | unshaded ms | shaded ms | shaded / unshaded | runs' ratios |")
print("|---|---|---|---|---|---|")
for build in builds:
    tag = build.replace("/", "_").replace(".", "_")
    for scene in ("prosthesis_fit", "scalpel_rehearsal"):
        plain, shaded = medians(tag, scene), medians(tag, scene + "_shaded")
        ratios = ", ".join(f"{s / p:.2f}" for p, s in zip(plain, shaded))
        print(f"| {build} | {scene} | {statistics.median(plain):.1f} | {statistics.median(shaded):.1f} | "
              f"{statistics.median(shaded) / statistics.median(plain):.2f} | {ratios} |")
PY
