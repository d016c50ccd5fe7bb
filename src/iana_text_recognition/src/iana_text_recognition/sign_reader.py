"""Reads a door sign: the thesis' two detectors find the room number and the name lines, a line recogniser
reads each deskewed crop, then wrapped lines are joined and the texts corrected (ROS-free)."""

import logging
import time
from dataclasses import dataclass, field
from typing import List, Optional, Sequence, Tuple

import cv2
import numpy as np

from .deskew import deskew, grown_rotation
from .detection_config import NAME_DETECTION_DEFAULTS, NUMBER_DETECTION_DEFAULTS, DetectorConfig
from .illumination import binarize_text, flatten_illumination, to_gray
from .lexicon import Lexicon, RoomNumberGrammar
from .line_joining import Line, join_wrapped_lines, merge_same_line_boxes, split_stacked_lines
from .text_detector import Box, detect_text_boxes, line_blobs, remove_background_pattern

LOG = logging.getLogger(__name__)

KIND_ROOM_NUMBER = 0  # same values as iana_msgs/TextInImage
KIND_NAME_LINE = 1

FHNW_ROOM_PATTERN = r'[0-9]\.[0-9][A-Z][0-9]{0,2}'


@dataclass
class ReaderConfig:
    """Everything the reader needs; the node fills it from config/text_recognition.yaml."""

    name_detection: DetectorConfig = NAME_DETECTION_DEFAULTS
    number_detection: DetectorConfig = NUMBER_DETECTION_DEFAULTS
    # The thesis' kernels are in px of its zoom frames, where a name line was ~30 px high; frames are
    # rescaled so that the median detected name line gets this height (room digits are ~3x taller).
    reference_name_line_height_px: float = 40.0
    min_scale: float = 0.5
    min_line_height_px: int = 6           # smallest text line looked for at the native scale
    estimate_min_text_ratio: float = 0.35  # a horizontal-only smear fills less of a line's box
    estimate_close_height_px: int = 3     # px; a little vertical smear keeps slanted (oblique) lines whole
    max_scale: float = 4.0
    # Region searched around the lines found at the native scale, in line heights (left, up, right, down).
    region_margin_lines: Sequence[float] = (4.0, 9.0, 8.0, 4.0)
    # Lighting estimate: wider than the room number's strokes (~20 px at the reference scale).
    background_kernel_px: int = 61
    # A pixel is text when darker than this share of the local paper brightness (printed text: < 0.5;
    # blur at the hard level lifts thin strokes to ~0.7).
    max_text_brightness: float = 0.75
    # RapidOCR reads crops of the shadow-free image (True) or of the camera image (False); Tesseract
    # always gets the shadow-free image.
    recognize_flattened: bool = False
    crop_padding_ratio: float = 0.2       # of the box height, so ascenders and the deskew stay inside
    max_deskew_deg: float = 10.0          # larger estimates are noise (short words); keystone is smaller
    # The sign region is levelled before detection when its long lines slant more than min_level_deg (a plate
    # seen off the image centre by the pitched zoom camera rolls by a few degrees: the axis-aligned boxes of
    # slanted lines then fuse rows or split words). Up to max_level_deg; long lines: width >= 4 x height.
    min_level_deg: float = 0.7
    max_level_deg: float = 15.0
    same_line_gap_ratio: float = 1.0      # of the line height: wider gaps are separate texts
    stacked_line_height_ratio: float = 1.7  # boxes taller than this x the median are fused rows: split
    line_join_max_squared_distance_px2: float = 300.0  # px^2 at the reference scale; thesis 200 (README)
    room_number_engine: str = 'rapidocr'
    name_line_engine: str = 'rapidocr'
    min_confidence: float = 0.5           # drop recognitions below this (false detections read as noise)
    min_name_line_chars: int = 2
    room_number_patterns: Sequence[str] = (FHNW_ROOM_PATTERN,)
    max_room_substitutions: int = 1
    lexicon_words: Sequence[str] = ()
    lexicon_phrases: Sequence[str] = ()
    lexicon_max_relative_distance: float = 0.25
    try_inverted: bool = True             # also read light-on-dark signs when no room number was found
    full_detection_fallback: bool = False  # RapidOCR's own detector when the morphology finds nothing
    fallback_max_side_px: int = 1280


@dataclass(frozen=True)
class TextReading:
    text: str
    kind: int
    box: Box           # px in the input image
    confidence: float  # 0..1
    raw_text: str = ''  # before correction


@dataclass
class ReadResult:
    readings: List[TextReading] = field(default_factory=list)
    scale: float = 1.0
    used_fallback: bool = False
    seconds: float = 0.0

    @property
    def room_numbers(self) -> List[str]:
        return [r.text for r in self.readings if r.kind == KIND_ROOM_NUMBER]

    @property
    def name_lines(self) -> List[str]:
        return [r.text for r in self.readings if r.kind == KIND_NAME_LINE]


@dataclass
class _Candidate:
    box: Box          # working-image px
    from_number_detector: bool
    crop: np.ndarray = None
    text: str = ''
    confidence: float = 0.0


class SignReader:
    """Door-sign reader. engines maps engine name -> object with recognize(crops) -> [(text, conf)]."""

    def __init__(self, config: ReaderConfig, engines: dict):
        self.config = config
        for needed in (config.room_number_engine, config.name_line_engine):
            if needed not in engines:
                raise ValueError('engine %r is configured but not available (have %s)' % (needed, sorted(engines)))
        self.engines = engines
        self.grammar = RoomNumberGrammar(config.room_number_patterns, config.max_room_substitutions)
        self.lexicon = Lexicon(config.lexicon_words, config.lexicon_phrases, config.lexicon_max_relative_distance)

    # -- scale and region --------------------------------------------------------------------------
    def plan(self, gray: np.ndarray) -> Tuple[float, Box, float]:
        """Finds line-shaped text at the native scale; returns the magnification that brings the median
        line to the reference height, the region around those lines where the sign can be
        (the room number sits up to ~7 line heights above the first name line), and the median slant [deg]
        of the long lines (0 if there are none). (1.0, whole image, 0.0) if no line is found.
        """
        height, width = gray.shape
        whole = Box(0, 0, width, height)
        binary = binarize_text(flatten_illumination(gray, self.config.background_kernel_px),
                               self.config.max_text_brightness)
        # The name detector's steps with a (nearly) horizontal smear: at an unknown scale the thesis' 10 px
        # vertical closing would fuse small lines into one block and hide their height. The rotated
        # rectangle of each blob measures a line's height also when perspective slants it.
        boxes, heights, slants = [], [], []
        for box, rotated_height, rotated_width, slant in line_blobs(binary, self.config.name_detection.kernel_grad_shape,
                                                              (self.config.name_detection.kernel_close_shape[0],
                                                               self.config.estimate_close_height_px),
                                                              self.config.estimate_min_text_ratio):
            if (rotated_height >= self.config.min_line_height_px and rotated_width >= 2 * rotated_height
                    and box.height <= height / 4):
                boxes.append(box)
                heights.append(rotated_height)
                if rotated_width >= 4 * rotated_height:
                    slants.append(slant)
        if not boxes:
            return 1.0, whole, 0.0
        line = float(np.median(heights))
        scale = float(np.clip(self.config.reference_name_line_height_px / line,
                              self.config.min_scale, self.config.max_scale))
        m = self.config.region_margin_lines
        region = Box(int(min(b.x_min for b in boxes) - m[0] * line), int(min(b.y_min for b in boxes) - m[1] * line),
                     int(max(b.x_max for b in boxes) + m[2] * line), int(max(b.y_max for b in boxes) + m[3] * line))
        region = Box(max(0, region.x_min), max(0, region.y_min), min(width, region.x_max), min(height, region.y_max))
        return scale, region, float(np.median(slants)) if slants else 0.0

    # -- main entry ----------------------------------------------------------------------------------
    def read(self, image: np.ndarray) -> ReadResult:
        """Reads every room number and name line in image (BGR or gray, 8 bit). Raises ValueError on bad input."""
        start = time.perf_counter()
        gray = to_gray(image)
        if gray.shape[0] < 16 or gray.shape[1] < 16:
            raise ValueError('image too small: %dx%d' % (gray.shape[1], gray.shape[0]))
        readings, scale = self._read_polarity(gray)
        if self.config.try_inverted and not any(r.kind == KIND_ROOM_NUMBER for r in readings):
            # Light text on a dark panel (other buildings' signs): the same pipeline on the negative.
            inverted, inverted_scale = self._read_polarity(255 - gray)
            if any(r.kind == KIND_ROOM_NUMBER for r in inverted):
                readings, scale = inverted, inverted_scale
        result = ReadResult(readings=readings, scale=scale)
        if not readings and self.config.full_detection_fallback and 'rapidocr' in self.engines:
            result.readings = self._fallback(image)
            result.used_fallback = True
        result.seconds = time.perf_counter() - start
        return result

    def _read_polarity(self, gray: np.ndarray) -> Tuple[List[TextReading], float]:
        scale, region, slant = self.plan(gray)
        work = gray[region.y_min:region.y_max, region.x_min:region.x_max]
        if abs(scale - 1.0) > 0.05:
            interpolation = cv2.INTER_CUBIC if scale > 1.0 else cv2.INTER_AREA
            work = cv2.resize(work, None, fx=scale, fy=scale, interpolation=interpolation)
        else:
            scale = 1.0
        level = None
        if self.config.min_level_deg <= abs(slant) <= self.config.max_level_deg:
            work_shape = work.shape
            work, matrix = level_image(work, slant)
            level = (matrix, work_shape)
        flat = flatten_illumination(work, self.config.background_kernel_px)
        binary = binarize_text(flat, self.config.max_text_brightness)
        candidates = self._detect(binary)
        self._crop(candidates, flat, work, binary)
        self._recognize(candidates)
        return self._interpret(candidates, scale, (region.x_min, region.y_min), level), scale

    # -- steps ---------------------------------------------------------------------------------------
    def _detect(self, binary: np.ndarray) -> List[_Candidate]:
        numbers = detect_text_boxes(binary, self.config.number_detection)
        names = detect_text_boxes(binary, self.config.name_detection)
        # The name detector also finds the big room number; the number detector's box wins there. A number
        # box around a block of much smaller lines (blurred name text that survived the pattern removal)
        # keeps its lines.
        names = [n for n in names
                 if not any(_overlap_ratio(n, m) > 0.5 and n.height > 0.6 * m.height for m in numbers)]
        names = merge_same_line_boxes(names, self.config.same_line_gap_ratio)
        names = split_stacked_lines(names, binary, self.config.stacked_line_height_ratio)
        return ([_Candidate(b, True) for b in numbers] + [_Candidate(b, False) for b in names])

    def _crop(self, candidates: List[_Candidate], flat: np.ndarray, camera: np.ndarray, binary: np.ndarray) -> None:
        height, width = flat.shape
        for c in candidates:
            pad = int(round(self.config.crop_padding_ratio * c.box.height))
            box = c.box.padded(pad, pad, width, height)
            engine = self.config.room_number_engine if c.from_number_detector else self.config.name_line_engine
            # Tesseract needs the shadow-free pixels; PP-OCR reads the camera pixels better (keeps spaces).
            source = flat if engine == 'tesseract' or self.config.recognize_flattened else camera
            crop = source[box.y_min:box.y_max, box.x_min:box.x_max]
            text_mask = binary[box.y_min:box.y_max, box.x_min:box.x_max]
            if c.from_number_detector:
                text_mask = remove_background_pattern(text_mask, self.config.number_detection.kernel_remove_background_shape)
                if self.config.room_number_engine == 'tesseract':
                    # The thesis' pre-processing: binary, tile pattern removed, dark text on white.
                    crop = 255 - text_mask
            c.crop, _ = deskew(crop, text_mask, self.config.max_deskew_deg)

    def _recognize(self, candidates: List[_Candidate]) -> None:
        groups = {}
        for c in candidates:
            engine = self.config.room_number_engine if c.from_number_detector else self.config.name_line_engine
            groups.setdefault(engine, []).append(c)
        for engine_name, group in groups.items():
            results = self.engines[engine_name].recognize([c.crop for c in group])
            for c, (text, confidence) in zip(group, results):
                c.text, c.confidence = text, confidence

    def _interpret(self, candidates: List[_Candidate], scale: float, offset: Tuple[int, int],
                   level: Optional[Tuple[np.ndarray, Tuple[int, ...]]] = None) -> List[TextReading]:
        def to_image(box: Box) -> Box:
            if level is not None:
                matrix, (height, width) = level[0], level[1][:2]
                b = unlevel_box(box, matrix)
                box = Box(max(0, b.x_min), max(0, b.y_min), min(width, b.x_max), min(height, b.y_max))
            b = box.scaled(1.0 / scale)
            return Box(b.x_min + offset[0], b.y_min + offset[1], b.x_max + offset[0], b.y_max + offset[1])

        rooms: List[TextReading] = []
        lines: List[Line] = []
        for c in candidates:
            if not c.text or c.confidence < self.config.min_confidence:
                continue
            room = self.grammar.parse(c.text)
            if room is not None:
                rooms.append(TextReading(room, KIND_ROOM_NUMBER, to_image(c.box), c.confidence, c.text))
                continue
            if c.from_number_detector:
                continue  # a tiled panel that does not read as a room number: shadow or clutter
            found = self.grammar.find_in_line(c.text)
            if found is not None:
                rooms.append(TextReading(found[0], KIND_ROOM_NUMBER, to_image(c.box), c.confidence, c.text))
                if len(found[1]) >= self.config.min_name_line_chars:
                    lines.append(Line(c.box, found[1], c.confidence))
                continue
            if len(c.text.strip()) >= self.config.min_name_line_chars:
                lines.append(Line(c.box, c.text, c.confidence))
        joined = join_wrapped_lines(lines, self.config.line_join_max_squared_distance_px2)
        names = [TextReading(self.lexicon.correct_line(l.text), KIND_NAME_LINE, to_image(l.box),
                             l.confidence, l.text) for l in joined]
        return _unique_rooms(rooms) + names

    def _fallback(self, image: np.ndarray) -> List[TextReading]:
        height, width = image.shape[:2]
        factor = min(1.0, self.config.fallback_max_side_px / float(max(height, width)))
        small = cv2.resize(image, None, fx=factor, fy=factor, interpolation=cv2.INTER_AREA) if factor < 1.0 else image
        readings = []
        for quad, text, confidence in self.engines['rapidocr'].detect_and_recognize(small):
            if confidence < self.config.min_confidence or not text:
                continue
            quad = quad / factor
            box = Box(int(quad[:, 0].min()), int(quad[:, 1].min()), int(quad[:, 0].max()), int(quad[:, 1].max()))
            found = self.grammar.find_in_line(text)
            if found is not None:
                readings.append(TextReading(found[0], KIND_ROOM_NUMBER, box, confidence, text))
                text = found[1]
            if len(text) >= self.config.min_name_line_chars:
                readings.append(TextReading(self.lexicon.correct_line(text), KIND_NAME_LINE, box, confidence, text))
        return readings


def level_image(image: np.ndarray, slant_deg: float) -> Tuple[np.ndarray, np.ndarray]:
    """Rotates image so that lines slanting by slant_deg run along x; the canvas grows so nothing is cut and
    the border repeats the edge pixels (a constant border would draw an edge the detectors find). Returns the
    levelled image and the 2x3 affine matrix from image to levelled px."""
    height, width = image.shape[:2]
    matrix, (out_width, out_height) = grown_rotation(width, height, slant_deg)
    levelled = cv2.warpAffine(image, matrix, (out_width, out_height), flags=cv2.INTER_LINEAR,
                              borderMode=cv2.BORDER_REPLICATE)
    return levelled, matrix


def unlevel_box(box: Box, matrix: np.ndarray) -> Box:
    """The axis-aligned box, in the image before level_image, around a box of the levelled image."""
    inverse = cv2.invertAffineTransform(matrix)
    corners = np.array([[box.x_min, box.y_min, 1.0], [box.x_max, box.y_min, 1.0],
                        [box.x_max, box.y_max, 1.0], [box.x_min, box.y_max, 1.0]])
    points = corners @ inverse.T
    return Box(int(np.floor(points[:, 0].min())), int(np.floor(points[:, 1].min())),
               int(np.ceil(points[:, 0].max())), int(np.ceil(points[:, 1].max())))


def _overlap_ratio(inner: Box, outer: Box) -> float:
    ix = max(0, min(inner.x_max, outer.x_max) - max(inner.x_min, outer.x_min))
    iy = max(0, min(inner.y_max, outer.y_max) - max(inner.y_min, outer.y_min))
    area = inner.width * inner.height
    return ix * iy / float(area) if area else 0.0


def _unique_rooms(rooms: List[TextReading]) -> List[TextReading]:
    """Keeps the most confident reading per overlapping box (both detectors may report the same number)."""
    kept: List[TextReading] = []
    for room in sorted(rooms, key=lambda r: -r.confidence):
        if not any(_overlap_ratio(room.box, k.box) > 0.5 or _overlap_ratio(k.box, room.box) > 0.5 for k in kept):
            kept.append(room)
    return sorted(kept, key=lambda r: (r.box.y_min, r.box.x_min))


def build_reader(config: ReaderConfig, language: str = 'deu', tesseract_timeout_sec: float = 5.0,
                 threads: int = 0) -> SignReader:
    """Creates the engines the config names and the reader; raises EngineUnavailable if one is missing."""
    from .ocr_engines import make_engine
    names = {config.room_number_engine, config.name_line_engine}
    if config.full_detection_fallback:
        names.add('rapidocr')
    engines = {n: make_engine(n, language, tesseract_timeout_sec, threads) for n in names}
    return SignReader(config, engines)
