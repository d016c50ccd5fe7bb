"""catkin_lint over the whole workspace reports no errors (warnings are printed, not failed)."""
import pathlib
import shutil
import subprocess

import pytest

SRC = pathlib.Path(__file__).resolve().parents[2]


def test_workspace_is_catkin_lint_clean():
    if shutil.which('catkin_lint') is None:
        pytest.fail('catkin_lint is not installed (scripts/apt-packages.txt lists catkin-lint)')
    # Debian's system packages are not in ROS_PACKAGE_PATH; --resolve-env lets lint find them via rospack.
    proc = subprocess.run(['catkin_lint', '-W0', '--quiet', '--resolve-env', str(SRC)],
                          capture_output=True, text=True, timeout=300)
    print(proc.stdout, proc.stderr)
    errors = [line for line in proc.stdout.splitlines() if ': error:' in line]
    assert errors == [] and proc.returncode == 0, '\n'.join(errors) or proc.stderr
