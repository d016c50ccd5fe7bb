"""Line recognisers behind one interface: Tesseract (the thesis' engine) and RapidOCR (PP-OCRv6 ONNX).

Each engine turns a list of line crops into (text, confidence in 0..1). Engine failures never escape:
a crop that crashes the engine comes back as ('', 0.0) and the error is counted, so one bad frame cannot
stop the node (Tesseract 5.3 once died with SIGFPE on a whitelisted noisy crop, perception-anchors.md).
"""

import logging
from typing import List, Sequence, Tuple

import cv2
import numpy as np

LOG = logging.getLogger(__name__)

Recognition = Tuple[str, float]


class EngineUnavailable(RuntimeError):
    """The engine's Python package or binary is missing."""


class TesseractLineEngine:
    """Tesseract through pytesseract, one subprocess per crop, page segmentation 'single line'."""

    name = 'tesseract'

    def __init__(self, language: str = 'deu', timeout_sec: float = 5.0, extra_config: str = ''):
        try:
            import pytesseract
        except ImportError as error:
            raise EngineUnavailable('pytesseract is not installed: %s' % error)
        self._tess = pytesseract
        try:
            languages = pytesseract.get_languages(config='')
        except Exception as error:  # TesseractNotFoundError, OSError: binary missing
            raise EngineUnavailable('tesseract binary not usable: %s' % error)
        if language not in languages:
            raise EngineUnavailable('tesseract language %r not installed (have %s)' % (language, languages))
        self._language = language
        self._timeout_sec = timeout_sec
        self._config = ('--psm 7 ' + extra_config).strip()
        self.failures = 0

    def recognize(self, crops: Sequence[np.ndarray]) -> List[Recognition]:
        return [self._recognize_one(crop) for crop in crops]

    def _recognize_one(self, crop: np.ndarray) -> Recognition:
        try:
            data = self._tess.image_to_data(crop, lang=self._language, config=self._config,
                                            timeout=self._timeout_sec, output_type=self._tess.Output.DICT)
        except Exception as error:  # TesseractError (crash), RuntimeError (timeout), OSError
            self.failures += 1
            LOG.warning('tesseract failed on a %dx%d crop: %s', crop.shape[1], crop.shape[0], error)
            return ('', 0.0)
        words, confidences = [], []
        for word, conf in zip(data.get('text', []), data.get('conf', [])):
            word = word.strip()
            if not word:
                continue
            words.append(word)
            confidences.append(max(0.0, float(conf)) / 100.0)
        if not words:
            return ('', 0.0)
        return (' '.join(words), float(np.mean(confidences)))


class RapidOcrEngine:
    """RapidOCR 3.x with the PP-OCRv6-small models that ship inside its wheel (nothing downloads)."""

    name = 'rapidocr'

    def __init__(self, threads: int = 0):
        try:
            from rapidocr import RapidOCR
            from rapidocr.ch_ppocr_rec.typings import TextRecInput
        except ImportError as error:
            raise EngineUnavailable('rapidocr (3.x) is not installed: %s' % error)
        # One crop per inference: a batch is padded to its widest crop, and a sign's lines differ a lot in
        # width (measured on simulator frames: 0.73 CPU-s per frame unbatched, 0.89 with batches of 6).
        params = {'Global.log_level': 'warning', 'Rec.rec_batch_num': 1}
        if threads > 0:
            for stage in ('Det', 'Rec', 'Cls'):
                params['%s.engine_cfg.intra_op_num_threads' % stage] = threads
        try:
            self._ocr = RapidOCR(params=params)
            # Loads the recogniser now (RapidOCR loads it lazily on the first call) and checks it runs.
            self._ocr(np.full((48, 160, 3), 255, np.uint8), use_det=False, use_cls=False, use_rec=True)
        except Exception as error:
            raise EngineUnavailable('rapidocr failed to load its models: %s' % error)
        self._rec_input = TextRecInput
        self.failures = 0

    def recognize(self, crops: Sequence[np.ndarray]) -> List[Recognition]:
        if not crops:
            return []
        images = [_to_bgr(crop) for crop in crops]
        try:
            output = self._ocr.text_rec(self._rec_input(img=images))
        except Exception as error:
            self.failures += 1
            LOG.warning('rapidocr recognition failed on %d crops: %s', len(images), error)
            return [('', 0.0)] * len(images)
        return [(str(text).strip(), float(score)) for text, score in zip(output.txts, output.scores)]

    def detect_and_recognize(self, image: np.ndarray) -> List[Tuple[np.ndarray, str, float]]:
        """Full DB detection + recognition; slow (seconds per frame), used when the morphology finds nothing."""
        try:
            output = self._ocr(_to_bgr(image), use_cls=False)
        except Exception as error:
            self.failures += 1
            LOG.warning('rapidocr detection failed: %s', error)
            return []
        if output.boxes is None or output.txts is None:
            return []
        return [(np.asarray(box, dtype=np.float32), str(text).strip(), float(score))
                for box, text, score in zip(output.boxes, output.txts, output.scores)]


def _to_bgr(image: np.ndarray) -> np.ndarray:
    if image.ndim == 2:
        return cv2.cvtColor(image, cv2.COLOR_GRAY2BGR)
    return image


def make_engine(name: str, language: str = 'deu', tesseract_timeout_sec: float = 5.0, threads: int = 0):
    """Builds the named engine ('tesseract' or 'rapidocr'); raises EngineUnavailable or ValueError."""
    if name == 'tesseract':
        return TesseractLineEngine(language=language, timeout_sec=tesseract_timeout_sec)
    if name == 'rapidocr':
        return RapidOcrEngine(threads=threads)
    raise ValueError('unknown OCR engine %r (use "tesseract" or "rapidocr")' % name)
