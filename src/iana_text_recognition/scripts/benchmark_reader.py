#!/usr/bin/env python3
"""Door-sign reader benchmark: synthetic FHNW-style signs at three levels and the real photos.

Prints exact-match rates for room numbers and name lines, character error rates and time per image.
Figures only; nothing here passes or fails. Run under `nice` on the shared machine:
    nice -n 10 python3 scripts/benchmark_reader.py --count 100
"""

import argparse
import csv
import os
import sys
import time

import cv2
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src'))

from iana_text_recognition.lexicon import levenshtein  # noqa: E402
from iana_text_recognition.sign_reader import ReaderConfig, build_reader  # noqa: E402
from iana_text_recognition.synthetic_signs import LEVELS, default_lexicon_entries, generate  # noqa: E402
from iana_text_recognition.text_recognition_config import DEFAULT_ROOM_PATTERNS  # noqa: E402


class Tally:
    def __init__(self):
        self.rooms = self.room_hits = 0
        self.room_errors = self.room_chars = 0
        self.lines = self.line_hits = 0
        self.line_errors = self.line_chars = 0
        self.seconds = []
        self.cpu_seconds = []
        self.misses = []

    def add_room(self, truth, read):
        self.rooms += 1
        self.room_hits += read == [truth]
        best = min((levenshtein(truth, r) for r in read), default=len(truth))
        self.room_errors += min(best, len(truth))
        self.room_chars += len(truth)
        if read != [truth]:
            self.misses.append('room %r -> %r' % (truth, read))

    def add_lines(self, truths, read):
        for truth in truths:
            self.lines += 1
            self.line_hits += truth in read
            best = min((levenshtein(truth, r) for r in read), default=len(truth))
            self.line_errors += min(best, len(truth))
            self.line_chars += len(truth)
            if truth not in read:
                closest = min(read, key=lambda r: levenshtein(truth, r)) if read else ''
                self.misses.append('line %r -> %r' % (truth, closest))

    def time(self, reader, image):
        start, cpu = time.perf_counter(), time.process_time()
        result = reader.read(image)
        self.seconds.append(time.perf_counter() - start)
        self.cpu_seconds.append(time.process_time() - cpu)
        return result

    def row(self, name):
        t = np.array(self.seconds) if self.seconds else np.zeros(1)
        c = np.array(self.cpu_seconds) if self.cpu_seconds else np.zeros(1)
        room = '%5.1f %% (%d/%d)  CER %.3f' % (100.0 * self.room_hits / max(1, self.rooms), self.room_hits, self.rooms,
                                               self.room_errors / max(1, self.room_chars))
        line = ('%5.1f %% (%d/%d)  CER %.3f' % (100.0 * self.line_hits / self.lines, self.line_hits, self.lines,
                                                self.line_errors / max(1, self.line_chars))) if self.lines else 'n/a'
        return '| %s | %s | %s | %.2f / %.2f / %.2f | %.2f / %.2f |' % (name, room, line, t.mean(), np.median(t), t.max(),
                                                               c.mean(), np.percentile(c, 95))


def make_config(args):
    phrases = list(default_lexicon_entries()) if args.lexicon else []
    return ReaderConfig(room_number_engine=args.room_engine, name_line_engine=args.name_engine,
                        lexicon_phrases=phrases, room_number_patterns=DEFAULT_ROOM_PATTERNS,
                        full_detection_fallback=args.fallback)


def run_synthetic(reader, args):
    for level in args.levels:
        tally = Tally()
        for sign in generate(args.count, level, args.seed):
            result = tally.time(reader, sign.image)
            tally.add_room(sign.content.room, result.room_numbers)
            tally.add_lines(sign.content.lines, result.name_lines)
        print(tally.row('synthetic %s (%d)' % (level, args.count)), flush=True)
        if args.show_misses:
            for miss in tally.misses[:args.show_misses]:
                print('    ', miss)


def run_real(reader, args):
    path = os.path.join(args.real_dir, 'labels.csv')
    if not os.path.exists(path):
        print('no real photos at %s' % args.real_dir)
        return
    tally = Tally()
    with open(path, encoding='utf-8') as stream:
        for row in csv.DictReader(stream):
            if not row['room_number']:
                continue
            image = cv2.imread(os.path.join(args.real_dir, row['file']))
            result = tally.time(reader, image)
            tally.add_room(row['room_number'], result.room_numbers)
    print(tally.row('real %s (%d)' % (os.path.basename(os.path.normpath(args.real_dir)), tally.rooms)))
    if args.show_misses:
        for miss in tally.misses[:args.show_misses]:
            print('    ', miss)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--count', type=int, default=100, help='synthetic signs per level')
    parser.add_argument('--levels', nargs='*', default=list(LEVELS))
    parser.add_argument('--seed', type=int, default=1)
    parser.add_argument('--room-engine', default='rapidocr', choices=('rapidocr', 'tesseract'))
    parser.add_argument('--name-engine', default='rapidocr', choices=('rapidocr', 'tesseract'))
    parser.add_argument('--no-lexicon', dest='lexicon', action='store_false')
    parser.add_argument('--fallback', action='store_true', help="RapidOCR's own detector when nothing is found")
    parser.add_argument('--real-dir', default='/work/shared/datasets/doorsigns/mit_door_sign_reader',
                        help="labels.csv + photos; '' to skip")
    parser.add_argument('--show-misses', type=int, default=0)
    args = parser.parse_args()
    reader = build_reader(make_config(args))
    print('| set | room numbers exact | name lines exact | wall s/image mean / median / max | CPU s/image mean / 95 % |')
    print('|---|---|---|---|---|')
    if args.count > 0:
        run_synthetic(reader, args)
    if args.real_dir:
        run_real(reader, args)


if __name__ == '__main__':
    main()
