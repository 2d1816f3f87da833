#!/usr/bin/env bash
# Replay's frame time against render's on the same states (the issue: replay
# adds under 5%): build/bench/replay_overhead_benchmark on sample sessions,
# each frame rendered by both passes in one process (the images compared).
# ROUNDS, FPS, SIZE, SLICES: rounds per session, sample rate, image size, slices.
set -euo pipefail
cd "$(dirname "$0")/.."
BENCH=build/bench/replay_overhead_benchmark
ROUNDS=${ROUNDS:-5}
FPS=${FPS:-10}
SIZE=${SIZE:-256}
SLICES=${SLICES:-128}
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
sessions=("$@")
[ ${#sessions[@]} -eq 0 ] && sessions=(sample_data/sessions/liquid_in_glass.jsonl sample_data/sessions/prosthesis_fit.jsonl)
for session in "${sessions[@]}"; do
  "$BENCH" "$session" --fps "$FPS" --width "$SIZE" --height "$SIZE" --slices "$SLICES" --rounds "$ROUNDS"
  echo
done
