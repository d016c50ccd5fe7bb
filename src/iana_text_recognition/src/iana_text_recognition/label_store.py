"""Door signs on disk: JSON written atomically (temp file, fsync, rename), so a crash never leaves half a file."""

import json
import logging
import os
import tempfile
from typing import Optional

from .door_sign_fusion import DoorSignMap, FusionConfig

LOG = logging.getLogger(__name__)


def save(sign_map: DoorSignMap, path: str) -> None:
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    handle, temporary = tempfile.mkstemp(prefix='.door_signs-', suffix='.tmp', dir=directory)
    try:
        with os.fdopen(handle, 'w', encoding='utf-8') as stream:
            json.dump(sign_map.to_dict(), stream, ensure_ascii=False, indent=1, sort_keys=True)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temporary, path)
        directory_fd = os.open(directory, os.O_RDONLY)
        try:
            os.fsync(directory_fd)
        finally:
            os.close(directory_fd)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise


def load(path: str, config: FusionConfig) -> Optional[DoorSignMap]:
    """The stored signs, or None if there is no file. A corrupt file is moved aside (path + '.corrupt')
    and reported with ValueError, so the user's data is kept for inspection and not overwritten."""
    if not os.path.exists(path):
        return None
    try:
        with open(path, encoding='utf-8') as stream:
            return DoorSignMap.from_dict(json.load(stream), config)
    except (ValueError, KeyError, TypeError, AttributeError) as error:
        aside = path + '.corrupt'
        os.replace(path, aside)
        raise ValueError('corrupt door-sign file %s (moved to %s): %s' % (path, aside, error))
