"""The door-sign mapper's parameter groups (geometry, fusion, viewpoints, correction) from parameter dicts,
checked (ROS-free): an unknown key is an error (a typo must not pass silently); a value of the wrong type or
out of its range is a logged error and the field keeps its default, so one bad value does not stop the node
or, worse, silently switch a check off (min_room_reads 0 would label a sign from one misreading)."""

import math
from typing import Callable, Dict, Optional, Tuple

# (class name, field) -> (lowest, highest, lowest allowed itself, highest allowed itself); None = unbounded.
RANGES: Dict[Tuple[str, str], Tuple[Optional[float], Optional[float], bool, bool]] = {
    ('FusionConfig', 'min_room_reads'): (1, None, True, True),        # readings; 0 would accept any single read
    ('FusionConfig', 'min_line_reads'): (0, None, True, True),        # 0 = the share rule alone
    ('FusionConfig', 'variant_similarity'): (0.0, 1.0, False, True),  # difflib ratio; 0 would merge every line
    ('GeometryConfig', 'max_edge_depth_step'): (0.0, None, False, True),  # m; 0 would drop every slanted plate
    ('GeometryConfig', 'min_wall_span'): (0.0, None, True, True),     # m; 0 = no wall check
    ('GeometryConfig', 'wall_band'): (0.0, None, False, True),        # m
    ('GeometryConfig', 'max_wall_gap'): (0.0, None, True, True),      # m
}


def _problem(value, default, bounds) -> Tuple[object, Optional[str]]:
    """(converted value, None) or (None, why it is refused)."""
    if isinstance(default, bool):
        if isinstance(value, bool):
            return value, None
        return None, 'not a boolean'
    if isinstance(default, (int, float)):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return None, 'not a number'
        if not math.isfinite(float(value)):
            return None, 'not finite'
        if isinstance(default, int) and float(value) != int(value):
            return None, 'not a whole number'
        converted = type(default)(value)
        if bounds is not None:
            low, high, low_ok, high_ok = bounds
            if low is not None and (converted < low or (converted == low and not low_ok)):
                return None, 'must be %s %s' % ('>=' if low_ok else '>', low)
            if high is not None and (converted > high or (converted == high and not high_ok)):
                return None, 'must be %s %s' % ('<=' if high_ok else '<', high)
        return converted, None
    if isinstance(default, str):
        return (value, None) if isinstance(value, str) else (None, 'not a string')
    return value, None


def checked_config(cls, values, log_error: Callable[[str], None]):
    """cls (a frozen config dataclass) from `values`; raises ValueError on unknown keys or a non-dict."""
    if not isinstance(values, dict):
        raise ValueError('%s parameters must be a dict, got %r' % (cls.__name__, values))
    defaults = cls()
    fields = defaults.__dataclass_fields__
    unknown = set(values) - set(fields)
    if unknown:
        raise ValueError('unknown %s parameters: %s' % (cls.__name__, sorted(unknown)))
    kept = {}
    for key, value in values.items():
        default = getattr(defaults, key)
        converted, why = _problem(value, default, RANGES.get((cls.__name__, key)))
        if why is None:
            kept[key] = converted
        else:
            log_error('%s.%s = %r: %s; using the default %r' % (cls.__name__, key, value, why, default))
    return cls(**kept)
