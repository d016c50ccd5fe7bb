"""The sign generator: reproducible, labelled, and harder at higher levels."""

import numpy as np

from iana_text_recognition.lexicon import RoomNumberGrammar
from iana_text_recognition.sign_reader import FHNW_ROOM_PATTERN
from iana_text_recognition.synthetic_signs import LEVELS, generate


def test_same_seed_same_signs_and_valid_labels():
    a, b = generate(3, 'medium', seed=7), generate(3, 'medium', seed=7)
    grammar = RoomNumberGrammar([FHNW_ROOM_PATTERN], max_substitutions=0)
    for x, y in zip(a, b):
        assert x.content.room == y.content.room and x.content.lines == y.content.lines
        assert np.array_equal(x.image, y.image)
        assert x.image.shape == (960, 1280, 3) and x.image.dtype == np.uint8
        assert grammar.parse(x.content.room) == x.content.room
        assert 1 <= len(x.content.lines) <= 4
        assert (x.corners >= -1).all() and (x.corners[:, 0] <= 1281).all() and (x.corners[:, 1] <= 961).all()


def test_levels_get_harder():
    widths = {level: np.mean([s.meta['plate_width_px'] for s in generate(4, level, 3)]) for level in LEVELS}
    assert widths['easy'] > widths['medium'] > widths['hard']
    assert max(abs(s.meta['yaw_deg']) for s in generate(6, 'hard', 3)) > LEVELS['medium'].yaw_deg / 2
