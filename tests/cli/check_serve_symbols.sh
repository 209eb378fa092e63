#!/bin/bash
# The serve loop needs no simulator: the program built on it alone
# (examples/serve_robot) holds the runtime's ServeLoop and ShmPlant and no
# symbol of leggo's simulator or experiment layers, nor of MuJoCo, and loads
# no MuJoCo library.
# Usage: check_serve_symbols.sh LEGGO_SERVE_ROBOT
set -u
bin=$1
fail() { echo "FAIL: $*"; exit 1; }
symbols=$(nm -C "$bin") || fail "nm could not read $bin"
for wanted in "leggo::runtime::ServeLoop::update" "leggo::runtime::ShmPlant::next" "leggo::config::loadRobotSetup"; do
  grep -qF "$wanted" <<<"$symbols" || fail "$bin lacks $wanted: not the serve loop's program?"
done
found=$(grep -E "leggo::(sim|experiment)::|\bmj[a-z]*_[a-zA-Z]+|mujoco" <<<"$symbols" | head -5)
[ -z "$found" ] || fail "$bin links simulator code: $found"
libs=$(ldd "$bin") || fail "ldd could not read $bin"
grep -qi mujoco <<<"$libs" && fail "$bin loads MuJoCo: $(grep -i mujoco <<<"$libs")"
echo "serve without simulator: $(wc -l <<<"$symbols") symbols, none of the simulator's; all checks passed"
