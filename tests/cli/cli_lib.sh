# Shared by the CLI test scripts (sourced): a failure counter and a short
# flat-ground scenario using the shipped configuration under $src.
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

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
