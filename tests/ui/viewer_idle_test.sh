#!/usr/bin/env bash
# Draw on change only. With nothing to do the viewer sleeps in glfwWaitEvents:
# over 3 s without input it takes next to no CPU time (it used to redraw every
# frame, a core busy while idle). A wheel step (the camera) and a resize (the
# window) each render one frame anew.
# Run under xvfb-run: viewer_idle_test.sh DOVETAIL SCENE
set -u
dovetail=$1
scene=$2
log=$(mktemp)
"$dovetail" view "$scene" --verbose 2>"$log" &
pid=$!
finish() { kill "$pid" 2>/dev/null; wait "$pid" 2>/dev/null; rm -f "$log"; exit "$1"; }
# Waits (up to 2 minutes: llvmpipe on a busy machine) until the log holds N lines matching a pattern.
await() {
  for _ in $(seq 1200); do
    (( $(grep -c "$2" "$log") >= $1 )) && return 0
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  echo "expected $1 lines '$2' from the viewer:"; cat "$log"; finish 1
}
await 1 "waiting for input"
# utime + stime of the whole process (every thread), in clock ticks.
ticks() { awk '{print $14 + $15}' "/proc/$pid/stat"; }
before=$(ticks)
sleep 3
after=$(ticks)
used=$((after - before))
window=$((3 * $(getconf CLK_TCK)))
echo "idle viewer: $used of $window clock ticks"
# A tenth of one core for X server chatter and timers; redrawing takes most of a core.
if (( used * 10 > window )); then echo "busy while idle"; finish 1; fi
(( $(grep -c "rendered" "$log") == 1 )) || { echo "rendered again without a change:"; cat "$log"; finish 1; }

id=$(xdotool search --sync --name "Dovetail" | head -1)
# The wheel over the image (right of the 340-pixel panel) zooms: one frame anew.
xdotool mousemove --window "$id" 600 200 click 4
await 2 "rendered"
await 2 "waiting for input"
xdotool windowsize "$id" 900 500
await 1 "rendered 560x500"
await 3 "waiting for input"
echo "rendered on change:"; cat "$log"
finish 0
