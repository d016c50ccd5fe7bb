#!/usr/bin/env bash
# Map quality of IANA SLAM on a simulator run: the frontier explorer drives the robot (simulator +
# SLAM + move_base + explorers, iana_navigation's sim_exploration.launch), then SLAM's map and the
# simulator's sim/ground_truth/map are saved as PGM + YAML and compared by slam_eval.
# Needs iana_sim, iana_description, iana_move_base, iana_collision_detector, iana_driver and
# iana_navigation built in the same workspace (venv active, devel sourced).
# Usage: nice src/iana_slam_cpp/benchmark/sim_map_quality.sh [world] [time_allowance_s] [real_time_factor] [out_dir]
set -eo pipefail
WORLD="${1:-test_room}"
ALLOW="${2:-300}"
RTF="${3:-2.0}"
OUT="${4:-/tmp/sim_map_quality}"
mkdir -p "$OUT"
NAV="$(rospack find iana_navigation)"
PORT="${MQ_PORT:-$((20000 + RANDOM % 20000))}"   # MQ_PORT: a fixed master port
export ROS_MASTER_URI="http://localhost:${PORT}"
roslaunch -p "$PORT" "$NAV/test/integration/sim_exploration.launch" world:="$WORLD" real_time_factor:="$RTF" \
  > "$OUT/${WORLD}_launch.log" 2>&1 &
LAUNCH=$!
trap 'kill -INT "$LAUNCH" 2>/dev/null; wait "$LAUNCH" 2>/dev/null || true' EXIT
sleep 15
rosrun iana_slam_cpp map_saver_node map:=sim/ground_truth/map _prefix:="$OUT/${WORLD}_truth"
# The run's scans and TF, for an offline cost measurement: slam_offline --log $OUT/$WORLD.bag
rosbag record -q -O "$OUT/${WORLD}.bag" scan tf tf_static __name:=sim_map_quality_record &
python3 "$(dirname "$0")/tf_rate.py" _duration:=30 > "$OUT/${WORLD}_tf_rate.txt" 2>/dev/null &
TF_RATE=$!
echo "== $WORLD: frontier exploration (allowance ${ALLOW} s, real_time_factor $RTF)"
python3 "$NAV/test/integration/explore_coverage.py" _benchmark:=true _strategy:=frontier \
  _time_allowance:="$ALLOW" _sample_period:=10 2>/dev/null | grep -E '^(CURVE|RESULT)' || true
sleep 3   # the explorer's last map: SLAM publishes every map_update_interval (2 s)
rosservice call /slam/save_map "filename: {data: '$OUT/${WORLD}_slam'}" > /dev/null
rosrun iana_slam_cpp slam_eval --map "$OUT/${WORLD}_slam.yaml" --truth "$OUT/${WORLD}_truth.yaml"
wait "$TF_RATE" || true
cat "$OUT/${WORLD}_tf_rate.txt"
rosnode kill /sim_map_quality_record > /dev/null || true
kill -INT "$LAUNCH"; wait "$LAUNCH" || true
trap - EXIT
grep -E 'scans, mean .* ms per scan' "$OUT/${WORLD}_launch.log" | tail -1 || true
/usr/bin/time -f "slam_offline on the recorded bag: %U s user + %S s sys, %e s wall, %M KB peak" \
  rosrun iana_slam_cpp slam_offline --log "$OUT/${WORLD}.bag" --quiet
