#!/usr/bin/env bash
# The physics scenes' rates in the real window: each scene played for SECONDS (default 10) in
# `planner` under xvfb-run, the panel open; prints simulation steps/s and frames the view drew/s,
# from the module's counters before and after (scene.state), and the machine's load.
#   modules/physics-scenarios/bench/bench-scenes.sh [BUILD_DIR] [SECONDS] [SPEED]
set -euo pipefail
here="$(cd "$(dirname "$0")/../../.." && pwd)"
build="${1:-$here/build}"
seconds="${2:-10}"
speed="${3:-1}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '| scene | steps/s | frames drawn/s | simulated s per wall s | step (last) | frames sent / drawn |\n|---|---|---|---|---|---|\n'
for scene in particle-box falling-ball cloths-and-balls; do
  cat > "$tmp/$scene.json" <<JSON
{"module": "physics-scenarios", "steps": [
  {"call": "scene.select", "args": {"scenario": "$scene"}},
  {"call": "scene.speed", "args": {"factor": $speed}, "print": true},
  {"call": "scene.play", "args": {"for_s": $seconds}},
  {"wait_for": "scene.paused", "timeout_s": $((seconds + 60))},
  {"call": "scene.state", "print": true}]}
JSON
  xvfb-run -a -s "-screen 0 1280x800x24" "$build/bin/planner" --script "$tmp/$scene.json" \
    --screenshot "$tmp/$scene.png" > "$tmp/$scene.out" 2> "$tmp/$scene.err" || { cat "$tmp/$scene.err"; exit 1; }
  python3 - "$tmp/$scene.out" "$scene" "$seconds" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.startswith('{')]
a, b = rows[0], rows[1]
s = float(sys.argv[3])
steps = b['step'] - a['step']
frames = b['frames_drawn'] - a['frames_drawn']
print(f"| {sys.argv[2]} | {steps / s:.1f} | {frames / s:.1f} | {(b['time_s'] - a['time_s']) / s:.2f} | "
      f"{b['step_ms']:.1f} ms | {b['frames_sent'] - a['frames_sent']} / {frames} |")
PY
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
