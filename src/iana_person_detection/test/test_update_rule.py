"""The feature-update rule on Yale sequences (lighting, expression, glasses; real photos).

Each subject is enrolled from the "normal" photo only, then seen again and again under the other
conditions. Updates must never add a subject's frame to somebody else, and the subjects must stay
recognisable under every lighting condition (the learnt vectors widen each person's mean).
"""

import numpy as np
import pytest

from iana_person_detection.face_detection import DetectorConfig, create_detector, detect_faces
from iana_person_detection.face_embedding import FaceEmbedder
from iana_person_detection.face_matching import Gallery, KnownPerson, accepts_update, append_capped, identify

from photos import yale_images

SUBJECTS = ("subject01", "subject02", "subject03")
MIN_CONFIDENCE = 0.8   # the default of config/person_detection.yaml
CAP = 30


@pytest.fixture(scope="module")
def faces():
    config = DetectorConfig(scale_factor=1.0, hog_upsample=1)
    detector, embedder = create_detector(config), FaceEmbedder()
    out = {}
    for subject in SUBJECTS:
        for variant, image in yale_images(subject).items():
            boxes = detect_faces(detector, image, config)
            if boxes:   # HOG misses subject01.rightlight (half the face is dark)
                out[(subject, variant)] = embedder.embed(image, max(boxes, key=lambda b: b.width))
    return out


def recognised(gallery, faces):
    return {key for key, v in faces.items()
            if (identify(gallery, v[None, :], 0.5)[0] or KnownPerson(0, "", v)).name == key[0]}


def test_updates_never_merge_people_and_keep_recognising_across_lighting(faces):
    assert len(faces) >= 3 * 10
    ids = {s: k + 1 for k, s in enumerate(SUBJECTS)}
    gallery = Gallery([KnownPerson(ids[s], s, faces[(s, "normal")][None, :]) for s in SUBJECTS])
    before = recognised(gallery, faces)
    provenance = {s: [s] for s in SUBJECTS}
    learnt = 0
    for _ in range(3):                       # three visits, each through all conditions
        for subject in SUBJECTS:
            for (s, variant), vector in sorted(faces.items()):
                if s != subject or variant == "normal":
                    continue
                for other in SUBJECTS:       # what a mis-decided track would try to learn
                    if other != subject:
                        assert not accepts_update(gallery, ids[other], vector, MIN_CONFIDENCE), (subject, variant, other)
                if accepts_update(gallery, ids[subject], vector, MIN_CONFIDENCE):
                    person = gallery.get(ids[subject])
                    gallery.put(KnownPerson(person.id, person.name, append_capped(person.vectors, vector, CAP)))
                    provenance[subject] = (provenance[subject] + [subject])[-CAP:]
                    learnt += 1
    after = recognised(gallery, faces)
    assert learnt > 0
    assert all(set(p) == {s} for s, p in provenance.items())
    assert before <= after
    for s in SUBJECTS:
        assert len(gallery.get(ids[s]).vectors) <= CAP
        lighting = [v for (subj, variant), v in faces.items() if subj == s and "light" in variant]
        assert identify(gallery, np.vstack(lighting), 0.5)[0].name == s
