#!/usr/bin/env bash
# Coverage vs simulated time, frontier and random explorer side by side, each in a fresh simulator + SLAM.
# Usage (in a built workspace, venv active, devel sourced):
#   nice src/iana_navigation/benchmark/explore_benchmark.sh [world] [time_allowance_s] [real_time_factor]
# Prints the CURVE lines (t_s coverage_% distance_m) and one RESULT line per strategy.
set -eo pipefail
WORLD="${1:-test_room_obstacles}"
ALLOW="${2:-300}"
RTF="${3:-2.0}"
HERE="$(cd "$(dirname "$0")" && pwd)"
PORT=$((20000 + RANDOM % 20000))
for STRATEGY in frontier random; do
  export ROS_MASTER_URI="http://localhost:${PORT}"
  roslaunch -p "$PORT" iana_navigation sim_exploration.launch world:="$WORLD" real_time_factor:="$RTF" \
    > "/tmp/explore_benchmark_${STRATEGY}.log" 2>&1 &
  LAUNCH=$!
  sleep 15
  echo "== $WORLD $STRATEGY (allowance ${ALLOW} s, real_time_factor $RTF)"
  python3 "$HERE/../test/integration/explore_coverage.py" _benchmark:=true _strategy:="$STRATEGY" \
    _time_allowance:="$ALLOW" _sample_period:=10 2>/dev/null | grep -E '^(CURVE|RESULT)' || true
  kill -INT "$LAUNCH"; wait "$LAUNCH" || true
  PORT=$((PORT + 1))
done
