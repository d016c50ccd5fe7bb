#!/usr/bin/env python3
"""Counts the test cases in catkin's JUnit result files and prints 'N passed, N failed[, N skipped]'.

Exit status 1 when any case failed or errored, when a result file is missing (catkin's run_tests writes a
MISSING-*.xml failure then) or unreadable, or when no test ran at all. Each <testcase> counts once, also
in gtest's nested <testsuites>/<testsuite> files, which catkin_test_results counts twice.
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET


def summarize(results_dir):
    """Returns (passed, failed, skipped, failure_lines) for every *.xml below results_dir."""
    passed = failed = skipped = 0
    lines = []
    for path in sorted(glob.glob(os.path.join(results_dir, '**', '*.xml'), recursive=True)):
        rel = os.path.relpath(path, results_dir)
        try:
            root = ET.parse(path).getroot()
        except (ET.ParseError, OSError) as error:
            failed += 1
            lines.append('FAILED: %s: unreadable result file (%s)' % (rel, error))
            continue
        cases = list(root.iter('testcase'))
        if not cases:
            # A result file without cases means the test binary or node never ran its tests.
            failed += 1
            lines.append('FAILED: %s: no test cases in result file' % rel)
            continue
        for case in cases:
            name = '%s.%s' % (case.get('classname'), case.get('name'))
            if case.find('failure') is not None or case.find('error') is not None:
                failed += 1
                lines.append('FAILED: %s: %s' % (rel, name))
            elif case.find('skipped') is not None:
                skipped += 1
            else:
                passed += 1
    return passed, failed, skipped, lines


def main(argv):
    results_dir = argv[1] if len(argv) > 1 else 'build/test_results'
    if not os.path.isdir(results_dir):
        print('FAILED: no result directory %s' % results_dir)
        print('0 passed, 1 failed')
        return 1
    passed, failed, skipped, lines = summarize(results_dir)
    for line in lines:
        print(line)
    if passed + failed == 0:
        print('FAILED: no test ran')
        failed = 1
    print('%d passed, %d failed' % (passed, failed) + (', %d skipped' % skipped if skipped else ''))
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
