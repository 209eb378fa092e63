#!/usr/bin/env bash
# `leggo plot` (issue 35): the standard figures of a flat run and of a run
# with a leg fault, each a real PNG, listed in plots.json with a unit on
# every axis and no legend over the data; columns as SVG with their units
# from log_columns.json; a time window; bad input refused (exit 2).
# Usage: plot.sh LEGGO SOURCE_DIR WORK_DIR
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
leggo=$(realpath "$1") src=$(realpath "$2") work=$(realpath "$3")/plot
source "$here/cli_lib.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

scenario flat 4.0 > flat.yaml
{ scenario fault 6.0; printf 'faults:\n  - {t: 3.0, type: limp, leg: RL, joint: tibia}\n'; } > fault.yaml
for s in flat fault; do
  timeout 300 "$leggo" run $s.yaml --out $s --quiet >$s.txt 2>&1 || fail "leggo run $s: exit $? ($(tail -3 $s.txt))"
done

figures_ok() {  # figures_ok FOLDER EXT NAME...: each NAME.EXT written, real, and well labelled in plots.json
  local dir=$1 ext=$2; shift 2
  /usr/bin/python3 - "$dir" "$ext" "$@" <<'PY'
import json, os, re, sys
folder, ext, names = sys.argv[1], sys.argv[2], sys.argv[3:]
index = {f["figure"]: f for f in json.load(open(os.path.join(folder, "plots.json")))["figures"]}
bad = []
for name in names:
    path = os.path.join(folder, f"{name}.{ext}")
    head = open(path, "rb").read(512) if os.path.exists(path) else b""
    if not (head.startswith(b"\x89PNG") if ext == "png" else b"<svg" in head or b"<?xml" in head):
        bad.append(f"{path}: not a {ext} file")
    elif os.path.getsize(path) < 10000:
        bad.append(f"{path}: {os.path.getsize(path)} bytes, too small to hold a figure")
    axes = index.get(name, {}).get("axes", [])
    if not axes:
        bad.append(f"{name}: not in plots.json")
    for a in axes:
        for label in (a["xlabel"], a["ylabel"]):
            if label and not re.search(r"\([^)]+\)$", label):
                bad.append(f"{name}: the axis label '{label}' has no unit")
        if a["legend_covers_axes"]:
            bad.append(f"{name}: a legend covers the axes '{a['ylabel']}'")
    if not any(a["legend"] for a in axes):
        bad.append(f"{name}: no legend")
print("\n".join(bad))
sys.exit(1 if bad else 0)
PY
}
standard="path joints joint_speeds foot_forces estimate sea_torques"
for s in flat fault; do
  timeout 300 "$leggo" plot $s >plot_$s.txt 2>&1 || fail "leggo plot $s: exit $? ($(tail -3 plot_$s.txt))"
  out=$(figures_ok $s/plots png $standard) || fail "leggo plot $s: $out"
done
timeout 300 "$leggo" plot fault --format both --since 2 --until 5 --out window >window.txt 2>&1 ||
  fail "leggo plot --format both --since --until: exit $? ($(tail -3 window.txt))"
out=$(figures_ok window svg $standard) || fail "--format both (svg): $out"
[ -s window/path.png ] || fail "--format both wrote no PNG"

timeout 300 "$leggo" plot fault body_x RL_fn RL_tibia_tau --format svg --out columns >columns.txt 2>&1 ||
  fail "leggo plot RUN COLUMN...: exit $? ($(tail -3 columns.txt))"
out=$(figures_ok columns svg columns) || fail "columns: $out"
grep -q '"ylabel": "body_x (m)"' columns/plots.json && grep -q '"ylabel": "RL_fn (N)"' columns/plots.json ||
  fail "the columns' units are not the log's: $(grep ylabel columns/plots.json)"

expect 2 "no column 'body_xx' \(did you mean body_x" "a column the log lacks" "$leggo" plot flat body_xx --out typo
expect 2 "is not a run folder" "a folder that is no run" "$leggo" plot "$work" --out none
expect 2 "must be after --since" "--until before --since" "$leggo" plot flat --since 3 --until 2 --out none2
expect 2 "no rows between" "a window past the run's end" "$leggo" plot flat --since 100 --out none3
[ "$failures" -eq 0 ] && { cd / && rm -rf "$work"; echo "plot: all checks passed"; }
exit "$failures"
