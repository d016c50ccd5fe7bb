#!/usr/bin/env bash
# Runs benchmark_navigation.py against a fresh simulator + move_base on its own ROS master.
# Usage: run_navigation_benchmark.sh WORLD GOALS PORT OUT.json [extra roslaunch args, e.g. thesis:=true]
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
rosrun iana_move_base benchmark_navigation.py --goals "$GOALS" --label "$WORLD $*" --out "$OUT" --world "$WORLD" ${BENCH_ARGS:-}
