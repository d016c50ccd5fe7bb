#!/usr/bin/env bash
# The main job: set up (idempotent), then start the whole robot. Extra arguments go to roslaunch,
# e.g. scripts/run.sh sim:=false   or   scripts/run.sh world:=test_room rviz:=true
set -eo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh"
# shellcheck disable=SC1091
source "$ROOT/.venv/bin/activate"
set +u
# shellcheck disable=SC1091
source "$ROOT/devel/setup.bash"
export ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"
exec roslaunch iana_start_up startup.launch "$@"
