# Shared by the CLI test scripts (sourced): a failure counter and a short
# flat-ground scenario using the shipped configuration under $src.
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
# Bad input ends in exit WANT_RC with a message, never a crash or a traceback.
expect() {  # expect WANT_RC PATTERN WHAT CMD...: exit status and a message matching PATTERN
  local want=$1 pattern=$2 what=$3; shift 3
  timeout 180 "$@" >out.txt 2>err.txt; local rc=$?
  [ "$rc" -eq "$want" ] || fail "$what: exit $rc, wanted $want ($(tail -3 err.txt))"
  grep -qE -- "$pattern" err.txt out.txt || fail "$what: no message matching '$pattern' ($(tail -3 err.txt))"
  grep -q "Traceback\|terminate called\|Aborted" err.txt && fail "$what: crashed ($(tail -3 err.txt))"
}

scenario() {  # scenario NAME DURATION > file
  cat <<YAML
name: $1
robot: $src/config/robots/bruce.yaml
controller: $src/config/controller.yaml
gaits: $src/config/gaits.yaml
terrain: {type: flat}
gait: tripod
step_frequency: 1.0
command:
  - {t: 0.0, vx: 0.3}
duration: $2
YAML
}
