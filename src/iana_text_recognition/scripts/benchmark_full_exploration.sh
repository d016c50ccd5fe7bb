#!/bin/bash
# The imvs_office door-sign benchmark end to end (benchmark/full_exploration.launch) on its own ROS master;
# prints the driver's figures and the CPU time of the whole launch. Usage (from a sourced workspace):
#   nice -n 10 src/iana_text_recognition/scripts/benchmark_full_exploration.sh [port] [explore_sec] [log] [bag]
# explore_sec: cap of the exploration in sim time (default 2700 s); the explore phase ends earlier when the
#   controller's Explore task ends (the explorer found no frontier left)
# bag: record texts_in_image and the true pose into this file (see benchmark/full_exploration.launch)
set -u
port=${1:-12210}
explore_sec=${2:-2700}
log=${3:-/tmp/full_exploration_$port.log}
bag=${4:-}
export ROS_MASTER_URI=http://localhost:$port ROS_HOSTNAME=localhost
export ROS_HOME=${ROS_HOME:-/tmp}/full_exploration_$port
mkdir -p "$ROS_HOME"
echo "load before: $(uptime)"
start=$(date +%s)
# bash's `time` reports the CPU of roslaunch and every node it started (they are its children).
TIMEFORMAT='cpu: user %U s, system %S s, wall %R s'
time roslaunch -p "$port" iana_text_recognition full_exploration.launch explore_sec:="$explore_sec" bag:="$bag" > "$log" 2>&1
echo "wall $(( $(date +%s) - start )) s; load after: $(uptime)"
sed -n '/=== imvs_office after exploration/,$p' "$log" | grep -v $'\x1b\|^process\[\|^\[' 
grep 'benchmark:' "$log" | tail -40
echo "mapper: graph in use: $(grep -c 'SLAM publishes its graph' "$log"); graph moves of signs: $(grep -c 'moved with their graph nodes' "$log"); map->odom jumps: $(grep -c 'map->odom jumped' "$log")"
