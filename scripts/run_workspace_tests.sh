#!/usr/bin/env bash
# Builds the catkin workspace given as $1 and runs all its tests; the closing line and the exit code come
# from scripts/test_summary.py, which counts every JUnit <testcase> once (catkin_test_results counts gtest
# cases twice, and `catkin_make run_tests` always exits 0).
set -o pipefail
WS="$(cd "${1:?usage: run_workspace_tests.sh WORKSPACE}" && pwd)"
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
VENV="${IANA_VENV:-$HERE/../.venv}"
# shellcheck disable=SC1091
source "$VENV/bin/activate"
cd "$WS"
export ROS_HOSTNAME=localhost
# One ROS_HOME per run: rostest logs and results must not mix with another run's.
export ROS_HOME="${ROS_HOME_FOR_TESTS:-$(mktemp -d /tmp/iana-test-roshome.XXXXXX)}"
RESULTS="$WS/build/test_results"
rm -rf "$RESULTS"

fail_build() {
  echo "BUILD FAILED: $1 (see the output above)"
  echo "0 passed, 1 failed"
  exit 1
}
# --force-cmake regenerates build/catkin_generated/setup_cached.sh, whose first version has an empty
# PYTHONPATH in a workspace with message packages (ros-on-debian.md pitfall 2).
catkin_make --force-cmake -j2 -DCMAKE_BUILD_TYPE=Release || fail_build "catkin_make"
catkin_make -j2 tests || fail_build "catkin_make tests"
# -j1: rostests start whole launch files; running them two at a time on 2 cores makes timing flaky.
catkin_make -j1 run_tests || echo "run_tests reported errors; the summary below has the details"
python3 "$HERE/test_summary.py" "$RESULTS"
