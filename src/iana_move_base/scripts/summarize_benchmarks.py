#!/usr/bin/env python3
"""Prints a markdown table from benchmark_navigation.py result files: summarize_benchmarks.py a.json b.json ..."""
import json
import sys


def fmt(pair, unit=''):
    return '–' if not pair or pair[0] is None else '%.3g / %.3g%s' % (pair[0], pair[1], unit)


def main():
    print('| run | goals (reachable) | success | contacts driving (stopped) | final error map, mean / max | final error true, mean / max'
          ' | yaw error, mean / max | path ratio, mean / max | time to goal, mean / max | unreachable aborted (max time)'
          ' | person contacts (robot commanded to move) | wall/furniture contacts, any direction |')
    print('|---|---|---|---|---|---|---|---|---|---|---|---|')
    for path in sys.argv[1:]:
        s = json.load(open(path))['summary']
        ratio = s.get('path_ratio_mean_max') or [None]
        if ratio[0] is None and s.get('path_ratio_goal_mean_max'):
            ratio = s['path_ratio_goal_mean_max']
        unr = '%d/%d (%s s)' % (s['unreachable_aborted'], s['unreachable'], s['unreachable_abort_time_max']) \
            if s['unreachable'] else '–'
        contacts = '%d (%s)' % (s['bumper_contacts'], s.get('bumper_contacts_while_stopped', 'n/a'))
        people = '%s (%s)' % (s.get('person_contacts', 'n/a'), s.get('person_contacts_robot_moving', 'n/a'))
        walls = str(s['wall_contacts']) if s.get('wall_contacts_measured') else 'not measured'
        print('| %s | %d (%d) | %d/%d | %s | %s | %s | %s | %s | %s | %s | %s | %s |' % (
            s['label'].strip() or path, s['goals'], s['reachable'], s['succeeded'], s['reachable'], contacts,
            fmt(s['error_map_mean_max'], ' m'), fmt(s['error_true_mean_max'], ' m'),
            fmt(s['yaw_error_map_mean_max'], ' rad'), fmt(ratio), fmt(s['time_mean_max'], ' s'), unr, people, walls))
        for f in s['failures']:
            print('|  ↳ failed | goal %s | state %s | %s |||||||||' % (f[0], f[1], f[2]))


if __name__ == '__main__':
    main()
