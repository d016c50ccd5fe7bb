"""The whole reader on real photos and a shadowed FHNW-style sign (fixtures in test/data), with both engines.

RapidOCR cases skip (with the reason) when the rapidocr package is absent, so a workspace without it
still tests the Tesseract path; the package list in README says how to install it.
"""

import os

import cv2
import numpy as np
import pytest

from iana_text_recognition.lexicon import levenshtein
from iana_text_recognition.ocr_engines import EngineUnavailable, TesseractLineEngine, make_engine
from iana_text_recognition.sign_reader import KIND_NAME_LINE, KIND_ROOM_NUMBER, ReaderConfig, SignReader
from iana_text_recognition.synthetic_signs import default_lexicon_entries
from iana_text_recognition.text_recognition_config import DEFAULT_ROOM_PATTERNS

DATA = os.path.join(os.path.dirname(__file__), 'data')


def _image(name):
    image = cv2.imread(os.path.join(DATA, name))
    assert image is not None, name
    return image


@pytest.fixture(scope='module')
def rapidocr():
    try:
        return make_engine('rapidocr')
    except EngineUnavailable as error:
        pytest.skip('rapidocr not installed: %s' % error)


@pytest.fixture(scope='module')
def tesseract():
    # Debian tesseract-ocr + deu is a hard dependency: no skip. A long timeout: the shared machine is loaded.
    return make_engine('tesseract', tesseract_timeout_sec=30.0)


def _reader(engines, room_engine, name_engine, **overrides):
    config = ReaderConfig(room_number_engine=room_engine, name_line_engine=name_engine,
                          room_number_patterns=DEFAULT_ROOM_PATTERNS,
                          lexicon_phrases=default_lexicon_entries(), **overrides)
    return SignReader(config, engines)


def test_shadowed_fhnw_sign_rapidocr(rapidocr):
    result = _reader({'rapidocr': rapidocr}, 'rapidocr', 'rapidocr').read(_image('fhnw_style_shadowed_8.1K4.jpg'))
    assert result.room_numbers == ['8.1K4']
    assert 'Hochschule für Life Sciences FHNW' in result.name_lines
    room = [r for r in result.readings if r.kind == KIND_ROOM_NUMBER][0]
    line = [r for r in result.readings if r.text == 'Hochschule für Life Sciences FHNW'][0]
    # Boxes are in the input image: the number sits above the name line, both on the plate (x 560..1100 px).
    assert room.box.y_max <= line.box.y_min
    assert 560 < room.box.x_min < line.box.x_max < 1100
    assert 0.5 <= room.confidence <= 1.0


def test_shadowed_fhnw_sign_tesseract_names(tesseract, rapidocr):
    result = _reader({'rapidocr': rapidocr, 'tesseract': tesseract}, 'rapidocr', 'tesseract').read(
        _image('fhnw_style_shadowed_8.1K4.jpg'))
    assert result.room_numbers == ['8.1K4']
    assert 'Hochschule für Life Sciences FHNW' in result.name_lines  # umlaut kept


@pytest.mark.parametrize('name, room', [('mit_32-069T.jpg', '32-069T'), ('mit_E14-102.jpg', 'E14-102'),
                                        ('mit_8-111.jpg', '8-111')])
def test_real_photos_rapidocr(rapidocr, name, room):
    result = _reader({'rapidocr': rapidocr}, 'rapidocr', 'rapidocr').read(_image(name))
    assert room in result.room_numbers


def test_tesseract_only(tesseract):
    """Without rapidocr the reader still works with Tesseract alone: the shadowed sign with its umlaut, and a
    real photo's room number (Tesseract misses others, e.g. 32-069T: the reason RapidOCR is the default)."""
    reader = _reader({'tesseract': tesseract}, 'tesseract', 'tesseract')
    result = reader.read(_image('fhnw_style_shadowed_8.1K4.jpg'))
    assert result.room_numbers == ['8.1K4']
    assert 'Hochschule für Life Sciences FHNW' in result.name_lines
    assert reader.read(_image('mit_E14-102.jpg')).room_numbers == ['E14-102']


def test_blank_and_noise_frames_give_nothing(tesseract):
    reader = _reader({'tesseract': tesseract}, 'tesseract', 'tesseract')
    assert reader.read(np.full((480, 640, 3), 200, np.uint8)).readings == []
    noise = np.random.default_rng(3).integers(0, 255, (480, 640), dtype=np.uint8)
    assert reader.read(noise).room_numbers == []


def test_bad_input_raises_value_error(tesseract):
    reader = _reader({'tesseract': tesseract}, 'tesseract', 'tesseract')
    with pytest.raises(ValueError):
        reader.read(np.zeros((8, 8), np.uint8))
    with pytest.raises(ValueError):
        reader.read(np.zeros((100, 100), np.float64))


def test_unknown_engine_is_refused(tesseract):
    with pytest.raises(ValueError):
        _reader({'tesseract': tesseract}, 'rapidocr', 'tesseract')
    with pytest.raises(ValueError):
        make_engine('easyocr')


def test_tesseract_crash_is_contained(tesseract, monkeypatch):
    """Tesseract 5.3 died with SIGFPE on one whitelisted crop (perception-anchors.md): the crop is skipped."""
    import pytesseract

    def crash(*args, **kwargs):
        raise pytesseract.TesseractError(-8, '')

    monkeypatch.setattr(pytesseract, 'image_to_data', crash)
    engine = TesseractLineEngine(timeout_sec=30.0)
    assert engine.recognize([np.full((40, 200), 255, np.uint8)]) == [('', 0.0)]
    assert engine.failures == 1


def test_missing_tesseract_language_is_reported():
    with pytest.raises(EngineUnavailable):
        TesseractLineEngine(language='xyz')


@pytest.mark.parametrize('name, room, lines', [
    ('sim_imvs_5.2B_heading8.jpg', '5.2B',
     ['Hochschule für Technik FHNW', 'Institut für Mobile und Verteilte Systeme', 'Prof. Dr. Jürg Lüthi']),
    ('sim_imvs_5.2D_oblique20.jpg', '5.2D',
     ['Hochschule für Technik FHNW', 'Institut für 4D-Technologien', 'Dr. Käthi Bösch']),
])
def test_simulator_sign_seen_off_centre_or_obliquely_reads_every_name_line(rapidocr, name, room, lines):
    """Where the robot really stops (heading off by up to move_base's 8.6 deg, or beside the sign) the plate is
    rolled by a few degrees: unlevelled, the name detector's axis-aligned boxes split lines into words
    ('Dr.', 'Käthi', 'Bösch') or lose them. The region is levelled by its lines' slant before detection."""
    image = _image(name)
    result = _reader({'rapidocr': rapidocr}, 'rapidocr', 'rapidocr').read(image)
    assert result.room_numbers == [room]
    assert result.name_lines == lines
    # Boxes come back in the input image's px, the lines below the room number, on the plate.
    boxes = {r.text: r.box for r in result.readings}
    def centre_y(box):
        return (box.y_min + box.y_max) / 2.0
    assert all(centre_y(boxes[room]) < centre_y(boxes[a]) < centre_y(boxes[b]) for a, b in zip(lines, lines[1:]))
    assert all(0 <= b.x_min < b.x_max <= image.shape[1] and 0 <= b.y_min < b.y_max <= image.shape[0]
               for b in boxes.values())


def test_level_image_rotates_a_slanted_line_flat_and_boxes_map_back():
    from iana_text_recognition.sign_reader import level_image, unlevel_box
    from iana_text_recognition.text_detector import Box, line_blobs
    image = np.zeros((200, 400), np.uint8)
    cv2.line(image, (50, 100), (350, 130), 255, 12)  # descends to the right by 5.7 deg
    (_, _, _, slant), = line_blobs(image, (2, 2), (20, 3), 0.35)
    assert slant == pytest.approx(5.71, abs=0.3)
    levelled, matrix = level_image(image, slant)
    (box, height, _, flat), = line_blobs(levelled, (2, 2), (20, 3), 0.35)
    assert abs(flat) < 0.5 and box.height < 20
    back = unlevel_box(box, matrix)  # the line's box in the original image holds both ends
    assert back.x_min <= 50 - 6 + 2 and back.x_max >= 350 + 6 - 2 and back.y_min <= 94 and back.y_max >= 136
