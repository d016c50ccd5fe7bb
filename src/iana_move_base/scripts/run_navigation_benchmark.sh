#!/usr/bin/env bash
# Runs benchmark_navigation.py against a fresh simulator + move_base on its own ROS master.
# Usage: run_navigation_benchmark.sh WORLD GOALS PORT OUT.json [extra roslaunch args, e.g. thesis:=true]
# With localization:=slam (IANA's SLAM mapping live) the goals start once SLAM has published its first map and
# SLAM_SETTLE seconds (default 10) more have passed; SLAM_SAVE=PREFIX saves SLAM's map there at the end.
set -eo pipefail
WORLD=$1; GOALS=$2; PORT=$3; OUT=$4; shift 4
export ROS_MASTER_URI=http://localhost:$PORT ROS_HOSTNAME=localhost
roscore -p "$PORT" >/dev/null 2>&1 &
CORE=$!
# Under load roscore can take seconds; a roslaunch started before it answers would start a second master.
for _ in $(seq 60); do rosparam get /run_id >/dev/null 2>&1 && break; sleep 1; done
roslaunch iana_move_base sim_navigation.launch world:="$WORLD" "$@" >"${OUT%.json}.launch.log" 2>&1 &
LAUNCH=$!
trap 'kill $LAUNCH 2>/dev/null; sleep 3; kill $CORE 2>/dev/null' EXIT
sleep 8
if [[ " $* " == *" localization:=slam "* ]]; then
  # Goals sent before SLAM's first map were aborted at once as "in unknown space" (a first run did that 4 times).
  timeout 120 rostopic echo -n 1 map/info >/dev/null 2>&1 || echo "no map from SLAM within 120 s" >&2
  sleep "${SLAM_SETTLE:-10}"
fi
rosrun iana_move_base benchmark_navigation.py --goals "$GOALS" --label "$WORLD $*" --out "$OUT" --world "$WORLD" ${BENCH_ARGS:-}
if [ -n "${SLAM_SAVE:-}" ]; then
  rosservice call slam/save_map "filename: {data: '$SLAM_SAVE'}" || echo "saving SLAM's map to $SLAM_SAVE failed" >&2
fi
