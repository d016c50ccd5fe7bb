"""Parameters of the thesis' two morphological text detectors (thesis section 4.13.1.1)."""

from dataclasses import dataclass
from typing import Optional, Tuple


@dataclass(frozen=True)
class DetectorConfig:
    """One morphological text detector. Shapes are (width, height) in px of the working image."""

    # Closing that fuses a background pattern (the room number's tiles) into a plain area; None: no pattern.
    kernel_remove_background_shape: Optional[Tuple[int, int]]
    # Rectangle of the morphological gradient that turns strokes into edges.
    kernel_grad_shape: Tuple[int, int]
    # Rectangle of the closing that smears the edges of one text line into one blob.
    kernel_close_shape: Tuple[int, int]
    # Share of blob pixels inside a contour's bounding box; text blobs are compact, clutter is not.
    threshold_min_text_ratio: float
    threshold_min_height: int  # px
    threshold_min_width: int  # px


# Thesis defaults for the name lines (plain background, text ~15-40 px high at 2 m with the zoom lens).
NAME_DETECTION_DEFAULTS = DetectorConfig(
    kernel_remove_background_shape=None,
    kernel_grad_shape=(2, 2),
    kernel_close_shape=(20, 10),
    threshold_min_text_ratio=0.5,
    threshold_min_height=15,
    threshold_min_width=50,
)

# Thesis defaults for the room number (large digits on a tiled panel).
NUMBER_DETECTION_DEFAULTS = DetectorConfig(
    kernel_remove_background_shape=(10, 10),
    kernel_grad_shape=(2, 2),
    kernel_close_shape=(100, 50),
    threshold_min_text_ratio=0.5,
    threshold_min_height=80,
    threshold_min_width=40,
)


def detector_config_from_dict(values: dict, defaults: DetectorConfig) -> DetectorConfig:
    """Builds a DetectorConfig from a parameter dict (e.g. ~name_detection), keeping defaults for missing keys."""

    def shape(key):
        value = values.get(key, getattr(defaults, key))
        if value is None:
            return None
        width, height = (int(v) for v in value)
        if width < 1 or height < 1:
            raise ValueError('%s must be two positive integers, got %r' % (key, value))
        return (width, height)

    ratio = float(values.get('threshold_min_text_ratio', defaults.threshold_min_text_ratio))
    if not 0.0 <= ratio <= 1.0:
        raise ValueError('threshold_min_text_ratio must be in [0, 1], got %r' % ratio)
    return DetectorConfig(
        kernel_remove_background_shape=shape('kernel_remove_background_shape'),
        kernel_grad_shape=shape('kernel_grad_shape'),
        kernel_close_shape=shape('kernel_close_shape'),
        threshold_min_text_ratio=ratio,
        threshold_min_height=int(values.get('threshold_min_height', defaults.threshold_min_height)),
        threshold_min_width=int(values.get('threshold_min_width', defaults.threshold_min_width)),
    )
