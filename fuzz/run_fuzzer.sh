#!/usr/bin/env bash
# One bounded libFuzzer run: TARGET for SECONDS from the checked-in seed
# corpus (fuzz/corpus/NAME) plus the project's own files of that kind, into a
# working corpus in the build folder. A crash, leak or sanitizer report fails
# the run and leaves the input in WORK/NAME-crashes/. Prints executions/s.
# Usage: run_fuzzer.sh TARGET NAME SECONDS SOURCE_DIR WORK_DIR
set -euo pipefail
target=$1 name=$2 seconds=$3 src=$4 work=$5/$2
mkdir -p "$work/corpus" "$work/crashes"
case $name in
  robot) seeds=("$src"/config/robots/*.yaml "$src"/tests/data/bad_robots/*.yaml) ;;
  gaits) seeds=("$src"/config/gaits.yaml) ;;
  controller) seeds=("$src"/config/controller.yaml) ;;
  scenario) seeds=("$src"/scenarios/*.yaml "$src"/tests/data/bad_scenarios/*.yaml) ;;
  plant) seeds=("$src"/config/plants/*.yaml) ;;
  *) seeds=() ;;
esac
for f in "${seeds[@]}"; do cp -f "$f" "$work/corpus/"; done
cd "$work"
# -max_len: configuration files are small; -rss_limit_mb well below the machine's 24 GiB.
# The YAML loaders get the dictionary of hostile numbers and cross-file keys.
dict=()
[ "$name" != cdr ] && dict=(-dict="$src/fuzz/dict/yaml.dict")
"$target" -max_total_time="$seconds" -max_len=16384 -rss_limit_mb=2048 -timeout=10 "${dict[@]}" \
  -artifact_prefix="$work/crashes/" -print_final_stats=1 \
  "$work/corpus" "$src/fuzz/corpus/$name" 2>"$work/log.txt" || {
  tail -60 "$work/log.txt"
  echo "fuzz $name: FAILED, input in $work/crashes/"
  exit 1
}
runs=$(grep -m1 "stat::number_of_executed_units" "$work/log.txt" | awk '{print $2}')
rate=$(grep -m1 "stat::average_exec_per_sec" "$work/log.txt" | awk '{print $2}')
echo "fuzz $name: ${runs:-?} executions in ${seconds} s (${rate:-?}/s), no crash"
