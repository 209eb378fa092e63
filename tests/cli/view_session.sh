#!/usr/bin/env bash
# One `leggo view` session under the X server xvfb-run gave it, with a user's
# input sent to its window by xdotool once it is up.
# Usage (inside xvfb-run): view_session.sh LEGGO SCENARIO SECONDS PNG ACTION
#   ACTION: none | drive (30 × Up: 3 m/s asked; p to pause 3 s later)
#           | push (Ctrl + left drag, 300 px to the right, held 3 s)
set -u
leggo=$1 scenario=$2 seconds=$3 shot=$4 action=$5
"$leggo" view "$scenario" --seconds "$seconds" --screenshot "$shot" &
view=$!
# --seconds counts from when the window is up, so a slow start (the
# sanitizers) does not eat into the session.
w=""
for _ in $(seq 1 1200); do
  w=$(xdotool search --name "leggo view" 2>/dev/null | head -1)
  [ -n "$w" ] && break
  kill -0 $view 2>/dev/null || break
  sleep 0.1
done
if [ -z "$w" ]; then
  echo "view_session: no leggo view window appeared"
  kill $view 2>/dev/null
  wait $view
  exit 1
fi
# Standing up takes 3 s simulated, several times that of wall time under the
# sanitizers on a loaded machine: wait until the window's title says the
# robot stands (at most a minute), then drive it.
for _ in $(seq 1 600); do
  case $(xdotool getwindowname "$w" 2>/dev/null) in *" standing "* | *" walking "*) break ;; esac
  sleep 0.1
done
case $action in
  drive)
    xdotool key --window "$w" --repeat 30 --delay 10 Up
    sleep 3
    xdotool key --window "$w" p
    ;;
  push)
    xdotool mousemove --window "$w" 640 360
    xdotool keydown --window "$w" ctrl
    xdotool mousedown --window "$w" 1
    for _ in $(seq 1 30); do xdotool mousemove_relative -- 10 0; sleep 0.02; done
    sleep 3
    xdotool mouseup --window "$w" 1
    xdotool keyup --window "$w" ctrl
    ;;
  none) ;;
  *) echo "view_session: unknown action $action"; kill $view ;;
esac
wait $view
