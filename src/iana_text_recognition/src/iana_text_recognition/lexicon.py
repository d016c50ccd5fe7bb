"""Correction of recognised text against known words and the room-number grammar (thesis section 5.7.4:
"compare the recognised texts with possible words to detect errors")."""

import itertools
import re
from typing import Dict, Iterable, List, Optional, Sequence, Tuple


def levenshtein(a: str, b: str) -> int:
    if a == b:
        return 0
    if len(a) < len(b):
        a, b = b, a
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        current = [i]
        for j, cb in enumerate(b, 1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb)))
        previous = current
    return previous[-1]


def normalize_spaces(text: str) -> str:
    return ' '.join(text.split())


_FOLD = str.maketrans({'ä': 'a', 'ö': 'o', 'ü': 'u', 'Ä': 'a', 'Ö': 'o', 'Ü': 'u'})


def fold(text: str) -> str:
    """Case-, space- and umlaut-insensitive key (for matching user input such as "institut fur 4d")."""
    return ''.join(text.translate(_FOLD).replace('ß', 'ss').lower().split())


class Lexicon:
    """Known words and whole phrases; corrects an OCR line when a known entry is clearly the closest.

    A word is replaced only if its edit distance is within max_relative_distance of its length and no other
    entry is as close, so unknown names (a new person's surname) pass unchanged.
    """

    def __init__(self, words: Iterable[str] = (), phrases: Iterable[str] = (),
                 max_relative_distance: float = 0.25, min_word_length: int = 4):
        self.phrases = sorted({normalize_spaces(p) for p in phrases if p.strip()})
        vocabulary = {w for w in words if w.strip()}
        for phrase in self.phrases:
            vocabulary.update(phrase.split())
        self.words = sorted(vocabulary)
        self._by_folded: Dict[str, str] = {}
        for word in self.words:
            self._by_folded.setdefault(word.lower(), word)
        self.max_relative_distance = max_relative_distance
        self.min_word_length = min_word_length

    def __len__(self):
        return len(self.words)

    def _closest(self, text: str, entries: Sequence[str]) -> Optional[str]:
        limit = int(self.max_relative_distance * len(text))
        best, best_distance, tie = None, limit + 1, False
        for entry in entries:
            if abs(len(entry) - len(text)) > limit:
                continue
            distance = levenshtein(text, entry)
            if distance < best_distance:
                best, best_distance, tie = entry, distance, False
            elif distance == best_distance:
                tie = True
        if best is None or tie:
            return None
        return best

    def correct_word(self, word: str) -> str:
        exact = self._by_folded.get(word.lower())
        if exact is not None:
            return exact
        if len(word) < self.min_word_length:
            return word
        best = self._closest(word, self.words)
        return best if best is not None else word

    def correct_line(self, text: str) -> str:
        text = normalize_spaces(text)
        if not text:
            return text
        if self.phrases:
            # Spaces dropped or merged by the recogniser ("Institut für4D-Technologien") still match a phrase.
            squeezed = text.replace(' ', '')
            by_squeezed = {p.replace(' ', ''): p for p in self.phrases}
            best = self._closest(squeezed, list(by_squeezed))
            if best is not None:
                return by_squeezed[best]
        return ' '.join(self.correct_word(word) for word in text.split(' '))


# Characters an OCR engine confuses, per target class: what a read character may really be.
_AS_DIGIT = {'O': '0', 'o': '0', 'D': '0', 'Q': '0', 'I': '1', 'l': '1', 'i': '1', '|': '1', '!': '1',
             'Z': '2', 'z': '2', 'S': '5', 's': '5', 'B': '8', 'G': '6', 'T': '7', 'g': '9', 'q': '9'}
_AS_LETTER = {'0': 'O', '1': 'I', '2': 'Z', '5': 'S', '8': 'B', '6': 'G', '7': 'T', '4': 'A'}
_PUNCTUATION = str.maketrans({',': '.', '·': '.', '•': '.', ':': '.', '—': '-', '–': '-', '_': '-', '‐': '-'})


class RoomNumberGrammar:
    """Room numbers as a list of regular expressions (FHNW: 5.2C, 5.2H12), with confusion repair.

    parse() accepts a read text if it matches a pattern after at most max_substitutions swaps of
    look-alike characters (5<->S, 0<->O, 1<->I, 8<->B ...), preferring the fewest swaps.
    """

    def __init__(self, patterns: Sequence[str], max_substitutions: int = 1):
        if not patterns:
            raise ValueError('at least one room-number pattern is needed')
        self.patterns = [re.compile(p) for p in patterns]
        self.max_substitutions = max_substitutions

    def matches(self, text: str) -> bool:
        return any(p.fullmatch(text) for p in self.patterns)

    def parse(self, text: str) -> Optional[str]:
        candidate = ''.join(text.translate(_PUNCTUATION).split())
        if not candidate or len(candidate) > 16:
            return None
        upper = candidate.upper()
        for base in ((candidate, upper) if upper != candidate else (candidate,)):
            if self.matches(base):
                return base
        for swaps in range(1, self.max_substitutions + 1):
            found = self._repair(candidate, swaps)
            if found is not None:
                return found
        return None

    def _repair(self, text: str, swaps: int) -> Optional[str]:
        positions = [i for i, c in enumerate(text) if c in _AS_DIGIT or c in _AS_LETTER]
        for chosen in itertools.combinations(positions, swaps):
            options = []
            for i in chosen:
                c = text[i]
                options.append([alt for alt in (_AS_DIGIT.get(c), _AS_LETTER.get(c)) if alt])
            for replacement in itertools.product(*options):
                chars = list(text)
                for i, alt in zip(chosen, replacement):
                    chars[i] = alt
                fixed = ''.join(chars).upper()
                if self.matches(fixed):
                    return fixed
        return None

    def find_in_line(self, text: str) -> Optional[Tuple[str, str]]:
        """Finds a room number among the tokens of a line (also two tokens split by the recogniser).

        Returns (room_number, rest_of_line) or None.
        """
        tokens = text.split()
        spans: List[Tuple[int, int]] = [(i, i + 1) for i in range(len(tokens))]
        spans += [(i, i + 2) for i in range(len(tokens) - 1)]
        for start, end in spans:
            room = self.parse(''.join(tokens[start:end]))
            if room is not None and any(ch.isdigit() for ch in room):
                rest = ' '.join(tokens[:start] + tokens[end:]).strip(' |/-')
                return room, rest
        return None


def load_word_list(path: str) -> Tuple[List[str], List[str]]:
    """Reads a lexicon file: one entry per line; lines with a space are phrases; '#' starts a comment."""
    words, phrases = [], []
    with open(path, encoding='utf-8') as stream:
        for raw in stream:
            entry = raw.split('#', 1)[0].strip()
            if not entry:
                continue
            (phrases if ' ' in entry else words).append(entry)
    return words, phrases
