#!/usr/bin/env bash
# `leggo run --log mcap` (issue 35): a 20 s run logged as CSV, HDF5 and
# MCAP; the MCAP read back by Foxglove's own libraries (tests/mcap: the npm
# packages @mcap/core and @foxglove/rosmsg2-serialization, pinned in its
# package-lock.json and installed into this test's folder with npm ci), every
# message of every channel decoded and compared with log.csv
# (check_mcap_log.py). The three logs' sizes are printed side by side.
# Usage: log_mcap.sh LEGGO SOURCE_DIR WORK_DIR
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
leggo=$(realpath "$1") src=$(realpath "$2") work=$(realpath "$3")/log_mcap
source "$here/cli_lib.sh"
rm -rf "$work/run" "$work"/*.txt && mkdir -p "$work" && cd "$work" || exit 1

# The reader, once per lock file (kept between runs of the test).
reader=$work/reader
if ! cmp -s "$src/tests/mcap/package-lock.json" "$reader/package-lock.json" || [ ! -d "$reader/node_modules" ]; then
  rm -rf "$reader" && mkdir -p "$reader"
  cp "$src/tests/mcap/package.json" "$src/tests/mcap/package-lock.json" "$src/tests/mcap/read_mcap.mjs" "$reader/"
  (cd "$reader" && timeout 300 npm ci --no-audit --no-fund >npm.txt 2>&1) ||
    { echo "FAIL: npm ci of the MCAP reader: $(tail -5 "$reader/npm.txt")"; exit 1; }
fi
cp "$src/tests/mcap/read_mcap.mjs" "$reader/"

{ scenario mcap 20.0; } > mcap.yaml
timeout 600 "$leggo" run mcap.yaml --out run --log csv,hdf5,mcap --quiet >run.txt 2>&1 ||
  fail "leggo run --log csv,hdf5,mcap: exit $? ($(tail -3 run.txt))"
for f in log.csv log.h5 log.mcap; do [ -s "run/$f" ] || fail "no run/$f"; done
echo "log sizes for 20 s: log.csv $(stat -c %s run/log.csv) bytes, log.h5 $(stat -c %s run/log.h5) bytes," \
     "log.mcap $(stat -c %s run/log.mcap) bytes"
timeout 300 node "$reader/read_mcap.mjs" run/log.mcap >decoded.jsonl 2>node.txt ||
  fail "Foxglove's reader could not read log.mcap: $(tail -5 node.txt)"
/usr/bin/python3 "$here/check_mcap_log.py" run decoded.jsonl || fail "log.mcap does not hold what log.csv does"
expect 2 "not a log kind" "--log with a kind leggo does not write" "$leggo" run mcap.yaml --out bad --log csv,bag
[ "$failures" -eq 0 ] && { rm -rf "$work/run" "$work/decoded.jsonl"; echo "log mcap: all checks passed"; }
exit "$failures"
