"""The test harness itself: its summary counts every case once and a failure anywhere fails the run.

The end-to-end cases build throw-away catkin workspaces with scripts/run_workspace_tests.sh, the same
script `make test` uses, so a harness that swallowed failures would fail here.
"""
import os
import pathlib
import subprocess
import sys
import textwrap

import pytest

REPO = pathlib.Path(__file__).resolve().parents[3]
SCRIPTS = REPO / 'scripts'
sys.path.insert(0, str(SCRIPTS))
import test_summary  # noqa: E402


def _write(path, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(textwrap.dedent(text))


# ---------------------------------------------------------------- summary script on hand-made files
GTEST_XML = '''<?xml version="1.0"?>
<testsuites tests="2" failures="1" name="AllTests">
  <testsuite name="Grid" tests="2" failures="1">
    <testcase name="ok" classname="Grid"/>
    <testcase name="bad" classname="Grid"><failure message="1 != 2"/></testcase>
  </testsuite>
</testsuites>'''
PYTEST_XML = '''<?xml version="1.0"?>
<testsuites><testsuite name="pytest" tests="3">
  <testcase classname="t" name="a"/><testcase classname="t" name="b"><skipped/></testcase>
  <testcase classname="t" name="c"><error message="boom"/></testcase>
</testsuite></testsuites>'''


def test_summary_counts_each_case_once(tmp_path):
    _write(tmp_path / 'pkg' / 'gtest-grid.xml', GTEST_XML)
    _write(tmp_path / 'pkg' / 'pytest-unit.xml', PYTEST_XML)
    passed, failed, skipped, lines = test_summary.summarize(str(tmp_path))
    assert (passed, failed, skipped) == (2, 2, 1)
    assert any('Grid.bad' in line for line in lines) and any('t.c' in line for line in lines)


def test_summary_fails_on_unreadable_or_empty_result_files(tmp_path, capsys):
    _write(tmp_path / 'pkg' / 'ok.xml', '<testsuite><testcase classname="a" name="b"/></testsuite>')
    _write(tmp_path / 'pkg' / 'truncated.xml', '<testsuite><testcase')
    _write(tmp_path / 'pkg' / 'empty.xml', '<testsuite tests="0"/>')
    assert test_summary.main(['x', str(tmp_path)]) == 1
    assert capsys.readouterr().out.splitlines()[-1] == '1 passed, 2 failed'


def test_summary_fails_when_nothing_ran(tmp_path, capsys):
    assert test_summary.main(['x', str(tmp_path)]) == 1
    assert test_summary.main(['x', str(tmp_path / 'missing')]) == 1
    assert capsys.readouterr().out.splitlines()[-1] == '0 passed, 1 failed'


def test_summary_passes_a_clean_run(tmp_path, capsys):
    _write(tmp_path / 'pkg' / 'ok.xml', '<testsuite><testcase classname="a" name="b"/></testsuite>')
    assert test_summary.main(['x', str(tmp_path)]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == '1 passed, 0 failed'


# ---------------------------------------------------------------- end to end on real catkin workspaces
PACKAGE_XML = '''<?xml version="1.0"?>
<package format="2">
  <name>harness_probe</name><version>0.0.1</version><description>harness probe</description>
  <maintainer email="x@example.org">x</maintainer><license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
'''


def _probe_workspace(root, gtest_body, pytest_body, extra_cmake=''):
    pkg = root / 'src' / 'harness_probe'
    _write(pkg / 'package.xml', PACKAGE_XML)
    _write(pkg / 'CMakeLists.txt', '''
        cmake_minimum_required(VERSION 3.10)
        project(harness_probe)
        find_package(catkin REQUIRED)
        catkin_package()
        if(CATKIN_ENABLE_TESTING)
          catkin_add_gtest(probe_gtest test/probe_gtest.cpp)
          catkin_run_tests_target("pytest" "unit" "pytest-unit.xml"
            COMMAND "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/test --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-unit.xml")
        ''' + extra_cmake + '''
        endif()
        ''')
    _write(pkg / 'test' / 'probe_gtest.cpp', '#include <gtest/gtest.h>\n' + gtest_body +
           '\nint main(int argc, char** argv) { testing::InitGoogleTest(&argc, argv); return RUN_ALL_TESTS(); }\n')
    _write(pkg / 'test' / 'test_probe.py', pytest_body)
    return root


def _run_harness(workspace):
    env = {'PATH': '/usr/local/bin:/usr/bin:/bin', 'HOME': os.environ.get('HOME', '/root'),
           'IANA_VENV': str(REPO / '.venv'), 'LANG': 'C.UTF-8'}
    proc = subprocess.run(['bash', str(SCRIPTS / 'run_workspace_tests.sh'), str(workspace)],
                          capture_output=True, text=True, env=env, timeout=600)
    lines = proc.stdout.strip().splitlines()
    return proc.returncode, lines[-1] if lines else '', proc.stdout + proc.stderr


@pytest.mark.timeout(600)
def test_a_failing_gtest_pytest_or_missing_result_fails_the_run(tmp_path):
    ws = _probe_workspace(
        tmp_path,
        'TEST(Probe, Passes) { EXPECT_EQ(1, 1); }\nTEST(Probe, FailsOnPurpose) { EXPECT_EQ(1, 2); }',
        'def test_passes():\n    assert True\n\n\ndef test_fails_on_purpose():\n    assert 1 == 2\n',
        # A test target that never writes its result file: catkin records it as MISSING, a failure.
        '  catkin_run_tests_target("never" "writes" "never-writes.xml" COMMAND "true")\n')
    rc, last, output = _run_harness(ws)
    assert rc != 0, output
    assert last == '2 passed, 3 failed', output
    assert 'FailsOnPurpose' in output and 'test_fails_on_purpose' in output


@pytest.mark.timeout(600)
def test_a_clean_workspace_passes(tmp_path):
    ws = _probe_workspace(tmp_path, 'TEST(Probe, Passes) { EXPECT_EQ(1, 1); }',
                          'def test_passes():\n    assert True\n')
    rc, last, output = _run_harness(ws)
    assert (rc, last) == (0, '2 passed, 0 failed'), output


@pytest.mark.timeout(600)
def test_a_build_error_fails_the_run(tmp_path):
    ws = _probe_workspace(tmp_path, 'TEST(Probe, Passes) { EXPECT_EQ(1, 1); }\nthis does not compile;',
                          'def test_passes():\n    assert True\n')
    rc, last, output = _run_harness(ws)
    assert rc != 0, output
    assert 'BUILD FAILED' in output and last.endswith('1 failed'), output
