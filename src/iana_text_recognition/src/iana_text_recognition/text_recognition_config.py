"""Builds the reader configuration from a parameter dict (the node's private parameters, or a yaml file)."""

from typing import Sequence

from .detection_config import NAME_DETECTION_DEFAULTS, NUMBER_DETECTION_DEFAULTS, detector_config_from_dict
from .lexicon import load_word_list
from .sign_reader import FHNW_ROOM_PATTERN, ReaderConfig

# FHNW (5.2C, 5.2H12) and the building-dash-room style of other campuses (32-069T, E14-102).
GENERIC_ROOM_PATTERN = r'[A-Z]{0,2}[0-9]{1,3}-[0-9]{3,4}[A-Z]{0,2}'
DEFAULT_ROOM_PATTERNS: Sequence[str] = (FHNW_ROOM_PATTERN, GENERIC_ROOM_PATTERN)


def reader_config_from_params(params: dict) -> ReaderConfig:
    """Maps the documented parameter names (config/text_recognition.yaml) to a ReaderConfig."""
    defaults = ReaderConfig()
    words, phrases = list(params.get('lexicon_words', [])), []
    lexicon_file = params.get('lexicon_file', '')
    if lexicon_file:
        file_words, phrases = load_word_list(lexicon_file)
        words += file_words

    def get(name, cast):
        return cast(params.get(name, getattr(defaults, name)))

    return ReaderConfig(
        name_detection=detector_config_from_dict(params.get('name_detection', {}), NAME_DETECTION_DEFAULTS),
        number_detection=detector_config_from_dict(params.get('number_detection', {}), NUMBER_DETECTION_DEFAULTS),
        reference_name_line_height_px=get('reference_name_line_height_px', float),
        min_scale=get('min_scale', float),
        max_scale=get('max_scale', float),
        min_line_height_px=get('min_line_height_px', int),
        estimate_min_text_ratio=get('estimate_min_text_ratio', float),
        estimate_close_height_px=get('estimate_close_height_px', int),
        region_margin_lines=tuple(float(v) for v in params.get('region_margin_lines', defaults.region_margin_lines)),
        background_kernel_px=get('background_kernel_px', int),
        max_text_brightness=get('max_text_brightness', float),
        recognize_flattened=get('recognize_flattened', bool),
        crop_padding_ratio=get('crop_padding_ratio', float),
        max_deskew_deg=get('max_deskew_deg', float),
        same_line_gap_ratio=get('same_line_gap_ratio', float),
        stacked_line_height_ratio=get('stacked_line_height_ratio', float),
        try_inverted=get('try_inverted', bool),
        line_join_max_squared_distance_px2=get('line_join_max_squared_distance_px2', float),
        room_number_engine=get('room_number_engine', str),
        name_line_engine=get('name_line_engine', str),
        min_confidence=get('min_confidence', float),
        min_name_line_chars=get('min_name_line_chars', int),
        room_number_patterns=tuple(params.get('room_number_patterns', DEFAULT_ROOM_PATTERNS)),
        max_room_substitutions=get('max_room_substitutions', int),
        lexicon_words=tuple(words),
        lexicon_phrases=tuple(phrases),
        lexicon_max_relative_distance=get('lexicon_max_relative_distance', float),
        full_detection_fallback=get('full_detection_fallback', bool),
        fallback_max_side_px=get('fallback_max_side_px', int),
    )
