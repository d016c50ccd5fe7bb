"""128-d face embeddings with dlib's ResNet model, computed on the full-resolution image.

The 5-point landmark model aligns the face chip (150x150) from the original pixels inside the
detected box, so a box found on a downscaled image still yields a full-detail embedding
(thesis §3.9.2.2). The model files come from the face-recognition-models wheel; nothing downloads.
"""

import os
from typing import Optional

import numpy as np

from .face_detection import FaceBox, ModelError

EMBEDDING_SIZE = 128
LANDMARK_MODEL = "shape_predictor_5_face_landmarks.dat"
RECOGNITION_MODEL = "dlib_face_recognition_resnet_model_v1.dat"


def default_model_dir() -> str:
    """The models folder of the installed face_recognition_models package."""
    try:
        import face_recognition_models
    except ImportError as error:
        raise ModelError("face_recognition_models is not installed: %s" % error)
    return os.path.dirname(face_recognition_models.face_recognition_model_location())


class FaceEmbedder:
    """Turns a face box in an RGB image into a 128-d embedding (Euclidean distance compares faces)."""

    def __init__(self, model_dir: Optional[str] = None, num_jitters: int = 0):
        """Loads the landmark and ResNet models from model_dir (default: the installed wheel).

        Raises:
            ModelError: a model file is missing or unreadable.
        """
        import dlib
        directory = model_dir or default_model_dir()
        landmark_path = os.path.join(directory, LANDMARK_MODEL)
        recognition_path = os.path.join(directory, RECOGNITION_MODEL)
        for path in (landmark_path, recognition_path):
            if not os.path.isfile(path):
                raise ModelError("face model file missing: %s" % path)
        try:
            self._landmarks = dlib.shape_predictor(landmark_path)
            self._resnet = dlib.face_recognition_model_v1(recognition_path)
        except RuntimeError as error:
            raise ModelError("cannot load face models from %s: %s" % (directory, error))
        self._dlib = dlib
        self._num_jitters = int(num_jitters)

    def embed(self, rgb: np.ndarray, box: FaceBox) -> np.ndarray:
        """Embedding (128,) float32 of the face in box; rgb is the full-resolution (h, w, 3) image."""
        if rgb.ndim == 2:
            rgb = np.dstack([rgb, rgb, rgb])
        rect = self._dlib.rectangle(int(box.x_min), int(box.y_min), int(box.x_max) - 1, int(box.y_max) - 1)
        shape = self._landmarks(rgb, rect)
        descriptor = self._resnet.compute_face_descriptor(rgb, shape, self._num_jitters)
        return np.asarray(descriptor, dtype=np.float32)
