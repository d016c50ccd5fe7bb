#!/usr/bin/env python3
"""Prints a markdown table from benchmark_navigation.py result files: summarize_benchmarks.py a.json b.json ...

Errors are the simulator's ground truth (the true pose), contacts are counted in every direction (person contacts
from the people's true poses, wall/furniture contacts from the world's geometry where the file has them), and an
unreachable goal counts as handled when it was aborted within 30 s."""
import json
import statistics
import sys

UNREACHABLE_ABORT_LIMIT = 30.0  # [s] the requirement
ABORTED = 4                     # actionlib_msgs/GoalStatus
SUCCEEDED = 3


def mean_max(values, fmt='%.3f'):
    return '–' if not values else (fmt + ' / ' + fmt) % (statistics.mean(values), max(values))


def main():
    print('| run | goals (reachable) | success | person contacts (robot commanded to move within 0.3 s) '
          '| wall/furniture contacts | bumper presses driving (stopped) | final error (true), mean / max '
          '| yaw error (true), mean / max | path ratio, mean / max | time to goal, mean / max '
          '| unreachable aborted within 30 s (max time) |')
    print('|---|---|---|---|---|---|---|---|---|---|---|')
    total_goals = total_reachable = total_ok = 0
    for path in sys.argv[1:]:
        data = json.load(open(path))
        results = data['results']
        reach = [r for r in results if not r['unreachable']]
        ok = [r for r in reach if r['state'] == SUCCEEDED]
        unr = [r for r in results if r['unreachable']]
        people = sum(len(r.get('person_contacts', [])) for r in results)
        people_moving = sum(1 for r in results for c in r.get('person_contacts', []) if c['cmd_age'] < 0.3)
        walls = (str(sum(len(r.get('wall_contacts', [])) for r in results))
                 if data['summary'].get('wall_contacts_measured') else 'not measured')
        bumps = sum(r['bumps'] for r in results)
        bumps_stopped = sum(r.get('bumps_while_stopped', 0) for r in results)
        err = [r['error_true'] for r in ok if r.get('error_true') is not None]
        yaw = [abs(r['yaw_error_true']) for r in ok if r.get('yaw_error_true') is not None]
        ratio = [r['path_ratio'] for r in ok if r.get('path_ratio')]
        times = [r['time'] for r in ok]
        handled = [r for r in unr if r['state'] == ABORTED and r['time'] <= UNREACHABLE_ABORT_LIMIT]
        unr_text = '%d/%d (%.2f s)' % (len(handled), len(unr), max(r['time'] for r in unr)) if unr else '–'
        label = data['summary'].get('label', '').strip() or path
        total_goals += len(results)
        total_reachable += len(reach)
        total_ok += len(ok)
        print('| %s | %d (%d) | %d/%d | %d (%d) | %s | %d (%d) | %s m | %s rad | %s | %s s | %s |' % (
            label, len(results), len(reach), len(ok), len(reach), people, people_moving, walls, bumps,
            bumps_stopped, mean_max(err), mean_max(yaw), mean_max(ratio, '%.2f'), mean_max(times, '%.1f'), unr_text))
        for r in reach:
            if r['state'] != SUCCEEDED:
                print('|  ↳ failed | goal %s from %s | state %s | %s |||||||' % (r['goal'], r['start'], r['state'],
                                                                             r['text']))
    print('\n%d goals, %d reachable, %d reached' % (total_goals, total_reachable, total_ok))


if __name__ == '__main__':
    main()
