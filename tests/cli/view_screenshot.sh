#!/usr/bin/env bash
# `leggo view` under Xvfb, driven as a user would (xdotool sends keys and
# the mouse to its window; view_session.sh), and the run video's camera in
# the tunnel:
#   1. thirty presses of Up ask for 3 m/s: the keys' twist stops at the serve
#      limit (runtime.max_linear_speed, 1.5 m/s), the robot walks; p pauses
#   2. Ctrl-drag pushes the body, and it moves (4 cm for 145 N held 3 s, the
#      legs resisting; standing unpushed it stays within a millimetre)
#   3. in the tunnel, the viewer's and the video's pictures show the robot's
#      body, not a wall (check_screenshot.py --robot; the camera of before,
#      outside the walls, showed 0 % of it)
# Usage: view_screenshot.sh LEGGO SOURCE_DIR WORK_DIR
set -u
leggo=$1 src=$2 work=$3/view_screenshot
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
# shellcheck source=cli_lib.sh
source "$src/tests/cli/cli_lib.sh"
check() { /usr/bin/python3 "$src/tests/cli/check_screenshot.py" "$@"; }
session() { timeout 300 xvfb-run -a -s "-screen 0 1280x720x24" bash "$src/tests/cli/view_session.sh" "$leggo" "$@"; }
t0=$SECONDS
section() { echo "[$((SECONDS - t0)) s] $*"; }

section "1. keys: the twist is clamped; pause"
session "$src/scenarios/flat_tripod.yaml" 14 keys.png drive >keys.txt 2>&1 || fail "view (keys) failed: $(tail -3 keys.txt)"
cat keys.txt
grep -q "state walking" keys.txt || fail "the robot did not walk on the keys: $(tail -2 keys.txt)"
grep -q "command vx 1.50 vy 0.00 wz 0.00 (limits 1.50 m/s" keys.txt ||
  fail "the keys' twist is not held at the 1.5 m/s limit: $(tail -2 keys.txt)"
grep -q ", paused," keys.txt || fail "p did not pause: $(tail -2 keys.txt)"
check keys.png --robot 0.01 || fail "keys.png"

section "2. Ctrl-drag pushes the body"
session "$src/scenarios/flat_tripod.yaml" 10 push.png push >push.txt 2>&1 || fail "view (push) failed: $(tail -3 push.txt)"
cat push.txt
push=$(sed -nE 's/.*largest push ([0-9]+) N.*/\1/p' push.txt)
[ -n "$push" ] && [ "$push" -ge 100 ] || fail "the drag gave no push (${push:-none} N)"
moved=$(sed -nE 's/.*body at x ([-0-9.]+) m y ([-0-9.]+) m.*/\1 \2/p' push.txt)
awk -v xy="$moved" 'BEGIN { split(xy, p, " "); exit !(p[1] * p[1] + p[2] * p[2] > 0.01 * 0.01) }' ||
  fail "the pushed body did not move: at ($moved)"

section "3. the tunnel: the viewer and the video see the robot"
session "$src/tests/data/scenarios/tunnel_short.yaml" 3 tunnel.png none >tunnel.txt 2>&1 ||
  fail "view (tunnel) failed: $(tail -3 tunnel.txt)"
check tunnel.png --robot 0.02 || fail "the viewer in the tunnel"
timeout 600 "$leggo" run "$src/tests/data/scenarios/tunnel_short.yaml" --out video_run --video >run.txt 2>&1 ||
  fail "the tunnel video run failed: $(tail -3 run.txt)"
ffmpeg -loglevel error -y -ss 2.5 -i video_run/video.mp4 -frames:v 1 frame.png || fail "no frame from the video"
check frame.png --robot 0.02 || fail "the video in the tunnel"
# The size docs/guide/paper-evaluation.md gives.
size=$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 video_run/video.mp4)
[ "$size" = "800,450" ] || fail "the video is $size pixels, not 800,450"

section "done"
if [ "$failures" -eq 0 ]; then
  echo "viewer: all checks passed"
else
  echo "viewer: $failures checks failed"
  exit 1
fi
