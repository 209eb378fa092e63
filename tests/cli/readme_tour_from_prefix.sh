#!/usr/bin/env bash
# issue 35: the README's ten-line tour as a new user types it, from a folder
# that is no checkout, with only an installed prefix's bin/ on PATH (and the
# system's). Every line runs as written; two are bounded because they are
# long by design: the 360-run campaign is stopped after CAMPAIGN_S seconds
# (it must have started, and stop as a stop signal says: exit 143), and the
# viewer runs its 5 s under xvfb-run as written. `leggo serve … &` and
# `leggo teleop` run as a pair on a DDS domain of this test's own
# (ROS_DOMAIN_ID, which both read as ROS 2 does).
# Usage: readme_tour_from_prefix.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=$(realpath "$1") src=$(realpath "$2") work=$(realpath "$3")/readme_tour
source "$here/cli_lib.sh"
rm -rf "$work" && mkdir -p "$work/scratch" || exit 1
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.txt" 2>&1 || { echo "FAIL: cmake --install: $(tail -3 "$work/install.txt")"; exit 1; }
CAMPAIGN_S=60

# The tour: the code block under "## A ten-line tour", comments cut.
tour=$(awk '/^## A ten-line tour/{on=1} on&&/^```sh/{inblock=1; next} inblock&&/^```/{exit} inblock' "$src/README.md" |
       sed 's/ *#.*$//')
[ "$(grep -c '^leggo\|^xvfb-run' <<<"$tour")" -ge 8 ] || { echo "FAIL: no tour found in README.md: $tour"; exit 1; }

cd "$work/scratch" || exit 1
export PATH="$prefix/bin:/usr/bin:/bin" ROS_DOMAIN_ID=97
command -v leggo | grep -q "^$prefix/bin/leggo$" || fail "leggo on PATH is not the prefix's: $(command -v leggo)"
serve_pid= serve_log=
n=0
while IFS= read -r line; do
  [ -n "$line" ] || continue
  n=$((n + 1))
  log="$work/line$n.txt"
  case "$line" in
    *"leggo campaign "*)
      timeout --preserve-status -s TERM "$CAMPAIGN_S" bash -c "$line" >"$log" 2>&1; rc=$?
      [ "$rc" -eq 143 ] && grep -q "interrupted by Terminated; the campaign is incomplete" "$log" ||
        fail "'$line': exit $rc, not stopped as a stop signal says ($(tail -3 "$log"))"
      grep -q "^campaign .* runs, 2 at a time" "$log" || fail "'$line': it did not start: $(head -3 "$log")"
      ;;
    *"&")
      bash -c "${line%&}" >"$log" 2>&1 &
      serve_pid=$! serve_log=$log
      sleep 5  # its DDS participant up before teleop's first twist
      ;;
    *)
      timeout 600 bash -c "$line" >"$log" 2>&1; rc=$?
      [ "$rc" -eq 0 ] || fail "'$line': exit $rc ($(tail -3 "$log"))"
      ;;
  esac
  echo "ran: $line"
done <<<"$tour"
if [ -n "$serve_pid" ]; then
  wait "$serve_pid"; rc=$?
  [ "$rc" -eq 0 ] || fail "the served robot exited $rc"
  grep -q "DDS domain 97 " "$serve_log" || fail "serve did not take its domain from ROS_DOMAIN_ID: $(head -1 "$serve_log")"
  grep -qE "cmd_vel is clamped to [0-9.]+ m/s .* walks at most [0-9.]+ m/s straight ahead" "$serve_log" ||
    fail "serve did not say the limits a cmd_vel meets: $(head -3 "$serve_log")"
fi
for f in runs/flat/metrics.json runs/flat_report/report.html runs/push/video.mp4; do
  [ -s "$f" ] || fail "the tour did not write $f (from $(pwd))"
done
[ "$failures" -eq 0 ] && { rm -rf "$work"; echo "readme tour: all checks passed"; }
exit "$failures"
