#!/usr/bin/env bash
# Mapping-time comparison (issue 12): frontier exploration of one world, same seed, real time, once on the
# simulator's own topics (iana_navigation sim_exploration.launch, sim:=true) and once on the real drivers
# against the emulated devices (hil_exploration.launch, sim:=false emulate:=true); iana_navigation's
# explore_benchmark.py measures coverage of the ground truth over time in each.
# Usage (built workspace, venv active, devel sourced): hil_explore_comparison.sh [world] [allowance_s] [out_dir] [conditions...]
# Conditions run in the order given (e.g. "hil sim sim hil sim sim" for hil/sim and sim/sim pairs); run k of
# condition C writes <out_dir>/<k>_<C>.json/.log. MASTER_PORT (env) is the first master port, one per run.
set -eo pipefail
WORLD="${1:-test_room_obstacles}"
ALLOW="${2:-300}"
OUT="${3:-/tmp/hil_explore_comparison}"
shift 3 || shift $#
[ $# -gt 0 ] && CONDITIONS=("$@") || CONDITIONS=(sim hil)
BENCH="$(rospack find iana_navigation)/benchmark/explore_benchmark.py"
mkdir -p "$OUT"
PORT="${MASTER_PORT:-$((20000 + RANDOM % 20000))}"
K=0
for C in "${CONDITIONS[@]}"; do
  K=$((K + 1))
  N="$OUT/${K}_$C"
  export ROS_MASTER_URI="http://localhost:${PORT}"
  if [ "$C" = sim ]; then
    # iana_navigation keeps its exploration stack launch with its rostests
    roslaunch -p "$PORT" "$(rospack find iana_navigation)/test/integration/sim_exploration.launch" world:="$WORLD" \
      real_time_factor:=1.0 seed:=0 > "$N.log" 2>&1 &
    REMAP=()
  else
    roslaunch -p "$PORT" iana_hw_emulation hil_exploration.launch world:="$WORLD" seed:=0 > "$N.log" 2>&1 &
    REMAP=(sim/ground_truth/map:=hil_sim/sim/ground_truth/map sim/ground_truth/pose:=hil_sim/sim/ground_truth/pose)
  fi
  LAUNCH=$!
  sleep 15   # drivers connect, SLAM gets its first scans
  echo "== run $K $C $WORLD (allowance ${ALLOW} s, master $PORT, load $(cut -d' ' -f1-3 /proc/loadavg))"
  python3 "$BENCH" _strategy:=frontier _time_allowance:="$ALLOW" _sample_period:=1 _world:="$WORLD" \
    _out:="$N" "${REMAP[@]}" 2>>"$N.log" | grep -E '^(RESULT|CURVE)' || true
  kill -INT "$LAUNCH" 2>/dev/null || true
  wait "$LAUNCH" || true
  PORT=$((PORT + 1))
done
