#!/usr/bin/env bash
# Frame time of every intra-slab order against triangle count: the bench
# scene (bench_paper.json) with its sphere and torus tessellated finer, from
# about 1k to 1M triangles (the sphere three quarters, the torus a quarter;
# interlocked, so one bsp group). `bench/order_scaling.sh`, part of ./run bench.
# Prints: triangles, order, first frame ms (bsp: builds the tree), the
# median frame ms of FRAMES frames, and the bucketing stage's median.
set -euo pipefail
cd "$(dirname "$0")/.."
DOVETAIL=build/app/dovetail
FRAMES=${FRAMES:-5}
scenes=$(mktemp -d)
trap 'rm -rf "$scenes"' EXIT

echo "| triangles | order | first frame ms | frame ms (median of $FRAMES) | bucketing stage ms |"
echo "|---|---|---|---|---|"
for count in 1000 10000 100000 1000000; do
  scene="$scenes/scene_$count.json"
  python3 - "$count" "$scene" <<'PY'
import json, math, sys
count, path = int(sys.argv[1]), sys.argv[2]
scene = json.load(open("sample_data/scenes/bench_paper.json"))
rings = max(4, round(math.sqrt(0.75 * count / 4)))   # sphere: about 4 rings^2 triangles
tube = max(3, round(math.sqrt(0.25 * count / 8)))    # torus: 2 * segments * rings, segments = 4 rings
for mesh in scene["meshes"]:
    p = mesh["procedural"]
    if p["kind"] == "sphere":
        p["rings"], p["segments"] = rings, 2 * rings
    else:
        p["rings"], p["segments"] = tube, 4 * tube
json.dump(scene, open(path, "w"))
PY
  for order in none bsp adaptive per-pixel; do
    stats="$scenes/stats.json"
    "$DOVETAIL" render "$scene" --order "$order" --stats "$stats" -o "$scenes/image.png" >/dev/null
    first=$(tr -d ' \n' < "$stats" | grep -oE '"(bucketing_ms|upload_ms|drawing_ms)":[0-9.e+-]*' | awk -F: '{s += $2} END {print s}')
    triangles=$(tr -d ' \n' < "$stats" | grep -oE '"translucent_triangles":[0-9]*' | cut -d: -f2)
    out=$("$DOVETAIL" render "$scene" --order "$order" --bench "$FRAMES")
    frame=$(sed -n 's/^frame: median \([0-9.]*\) ms.*/\1/p' <<<"$out")
    bucketing=$(sed -n 's/^stages (median ms): bucketing \([0-9.]*\),.*/\1/p' <<<"$out")
    printf '| %s | %s | %.1f | %s | %s |\n' "$triangles" "$order" "$first" "$frame" "$bucketing"
  done
done
