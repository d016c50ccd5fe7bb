"""Checks on the message definitions themselves (no roscore): documented, units, constants."""
import pathlib
import re

import pytest

PKG = pathlib.Path(__file__).resolve().parents[1]
DEFINITIONS = sorted(p for d in ('msg', 'srv', 'action') for p in (PKG / d).glob('*.*'))
PHYSICAL = re.compile(r'^(float32|float64)(\[\d*\])?\s+(\w+)')


@pytest.mark.parametrize('path', DEFINITIONS, ids=lambda p: p.name)
def test_starts_with_a_comment_saying_what_it_is(path):
    first = path.read_text(encoding='utf-8').splitlines()[0]
    assert first.startswith('# ') and len(first) > 10, path


@pytest.mark.parametrize('path', DEFINITIONS, ids=lambda p: p.name)
def test_every_float_field_has_a_comment(path):
    for line in path.read_text(encoding='utf-8').splitlines():
        if PHYSICAL.match(line.strip()) and '=' not in line.split('#')[0]:
            assert '#' in line, '%s: float field without unit/meaning comment: %r' % (path.name, line)


def test_python_types_import_and_constants():
    import iana_msgs.msg as msg
    assert msg.BumperEvent.PRESSED == 1 and msg.BumperEvent.RIGHT == 2
    assert msg.CliffEvent.CLIFF == 1 and msg.WheelDropEvent.DROPPED == 1
    assert msg.TextInImage.KIND_NAME_LINE == 1
    assert len(msg.FaceVector().vector) == 128
    assert msg.ExploreResult.NO_FRONTIERS_LEFT == 2
    assert msg.Task.INTERRUPTED == 2


@pytest.mark.parametrize('path', DEFINITIONS, ids=lambda p: p.name)
def test_rosmsg_show_prints_the_fields(path):
    import subprocess
    tool = {'.msg': 'rosmsg', '.srv': 'rossrv', '.action': 'rosmsg'}[path.suffix]
    name = 'iana_msgs/' + path.stem + ('Goal' if path.suffix == '.action' else '')
    proc = subprocess.run([tool, 'show', name], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    first_field = next(line.split('#')[0].split()[1] for line in path.read_text(encoding='utf-8').splitlines()
                       if line.split('#')[0].strip() and '=' not in line.split('#')[0] and not line.startswith('---'))
    assert first_field in proc.stdout, proc.stdout
