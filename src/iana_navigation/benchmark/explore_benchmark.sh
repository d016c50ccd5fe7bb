#!/usr/bin/env bash
# Exploration benchmark: the whole stack (iana_sim, IANA SLAM, move_base, collision detector, iana_navigation)
# on its own master per strategy, explore_benchmark.py measuring against the ground truth, then the curves.
# Usage (in a built workspace, venv active, devel sourced):
#   nice src/iana_navigation/benchmark/explore_benchmark.sh <world name or yaml> <time_allowance_s> \
#        [real_time_factor] [out_dir] [strategies...]
# Writes <out_dir>/<world>_<strategy>.json/_map.png and <out_dir>/<world>_time.png/_path.png.
set -eo pipefail
WORLD="${1:-test_room_obstacles}"
ALLOW="${2:-180}"
RTF="${3:-2.0}"
OUT="${4:-/tmp/explore_benchmark}"
shift 4 || shift $#
[ $# -gt 0 ] && STRATEGIES=("$@") || STRATEGIES=(frontier random)
HERE="$(cd "$(dirname "$0")" && pwd)"
NAME="$(basename "$WORLD" .yaml)"
# roslaunch starts nodes in ROS_HOME: a world file must be given to the simulator as an absolute path
[ -f "$WORLD" ] && WORLD="$(cd "$(dirname "$WORLD")" && pwd)/$(basename "$WORLD")"
mkdir -p "$OUT"
# EXPLORE_PORT: first master port (one per strategy, counting up); a random one by default
PORT="${EXPLORE_PORT:-$((20000 + RANDOM % 20000))}"
JSONS=()
for STRATEGY in "${STRATEGIES[@]}"; do
  export ROS_MASTER_URI="http://localhost:${PORT}"
  roslaunch -p "$PORT" iana_navigation sim_exploration.launch world:="$WORLD" real_time_factor:="$RTF" \
    > "$OUT/${NAME}_${STRATEGY}.log" 2>&1 &
  LAUNCH=$!
  echo "== $NAME $STRATEGY (allowance ${ALLOW} s, real_time_factor $RTF, master $PORT)"
  python3 "$HERE/explore_benchmark.py" _strategy:="$STRATEGY" _time_allowance:="$ALLOW" _sample_period:=5 \
    _world:="$NAME" _out:="$OUT/${NAME}_${STRATEGY}" > "$OUT/${NAME}_${STRATEGY}.out" 2>>"$OUT/${NAME}_${STRATEGY}.log" &
  RECORDER=$!
  # the recorder waits in simulated time: if the stack dies (no clock any more), stop it
  while kill -0 "$RECORDER" 2>/dev/null; do
    kill -0 "$LAUNCH" 2>/dev/null || { echo "stack died, see $OUT/${NAME}_${STRATEGY}.log"; kill "$RECORDER"; }
    sleep 2
  done
  wait "$RECORDER" || true
  grep -E '^RESULT' "$OUT/${NAME}_${STRATEGY}.out" || true
  kill -INT "$LAUNCH" 2>/dev/null || true
  wait "$LAUNCH" || true
  [ -f "$OUT/${NAME}_${STRATEGY}.json" ] && JSONS+=("$OUT/${NAME}_${STRATEGY}.json")
  PORT=$((PORT + 1))
done
[ ${#JSONS[@]} -gt 0 ] && python3 "$HERE/plot_exploration.py" "$OUT/$NAME" "$NAME, IANA SLAM, allowance ${ALLOW} s" "${JSONS[@]}"
