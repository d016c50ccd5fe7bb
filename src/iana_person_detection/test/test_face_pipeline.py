"""Detection, embedding, matching and the whole pipeline on real photos (LFW, test/data)."""

import numpy as np
import pytest

from iana_person_detection.face_detection import (DetectorConfig, ModelError, create_detector,
                                                  detect_faces, region_of_interest)
from iana_person_detection.face_embedding import FaceEmbedder
from iana_person_detection.face_matching import Gallery, KnownPerson, identify
from iana_person_detection.pipeline import PersonDetectionPipeline, PipelineConfig
from iana_person_detection.person_tracker import TrackerConfig

from photos import frame_with, lfw_images

PEOPLE = ("Kofi_Annan", "Nancy_Pelosi", "Jacques_Chirac")
FULL = DetectorConfig(scale_factor=1.0, hog_upsample=1)


@pytest.fixture(scope="module")
def embedder():
    return FaceEmbedder()


@pytest.fixture(scope="module")
def embeddings(embedder):
    hog = create_detector(FULL)
    out = {}
    for person in PEOPLE:
        vectors = []
        for image in lfw_images(person):
            faces = centred_face(detect_faces(hog, image, FULL))
            if faces:   # HOG misses one photo (Jacques_Chirac_0006), see the detector test
                vectors.append(embedder.embed(image, faces[0]))
        out[person] = np.vstack(vectors)
    return out


def centred_face(boxes, size=250, radius=30):
    return [b for b in boxes if abs((b.x_min + b.x_max) / 2 - size / 2) <= radius
            and abs((b.y_min + b.y_max) / 2 - size / 2) <= radius]


@pytest.mark.parametrize("name", ["hog", "haar"])
def test_both_detectors_find_the_centred_face_in_nearly_every_photo(name):
    config = DetectorConfig(detector=name, scale_factor=1.0, hog_upsample=1)
    detector = create_detector(config)
    found = 0
    for person in PEOPLE:
        for image in lfw_images(person):
            faces = centred_face(detect_faces(detector, image, config))
            assert len(faces) <= 1
            if faces:
                assert 70 <= faces[0].width <= 160   # LFW faces are ~100 px wide
                found += 1
    # 22 photos; HOG misses Jacques_Chirac_0006 (head turned), Haar finds all.
    assert found >= 21


@pytest.mark.parametrize("name", ["hog", "haar"])
def test_boxes_from_the_downscaled_roi_are_in_full_resolution_pixels(name):
    photo = lfw_images("Kofi_Annan")[0]
    frame = frame_with(photo, 700, 150, zoom=2.0)     # face centre near (950, 400)
    config = DetectorConfig(detector=name, scale_factor=0.5, hog_upsample=0)
    [face] = detect_faces(create_detector(config), frame, config)
    assert abs((face.x_min + face.x_max) / 2 - 950) < 30 and abs((face.y_min + face.y_max) / 2 - 400) < 40
    roi = DetectorConfig(detector=name, scale_factor=0.5, start_x=600, end_x=1280, start_y=0, end_y=720)
    [inside] = detect_faces(create_detector(roi), frame, roi)
    assert abs(inside.x_min - face.x_min) < 12 and abs(inside.y_min - face.y_min) < 12
    outside = DetectorConfig(detector=name, scale_factor=0.5, start_x=0, end_x=600, start_y=0, end_y=720)
    assert detect_faces(create_detector(outside), frame, outside) == []


def test_region_of_interest_is_clipped_and_minus_one_means_whole_image():
    assert region_of_interest(DetectorConfig(start_x=-1), 640, 480) == (0, 0, 640, 480)
    assert region_of_interest(DetectorConfig(start_x=100, end_x=700, start_y=0, end_y=300), 640, 480) == (100, 0, 640, 300)


def test_same_person_is_closer_than_different_people(embeddings):
    kofi = embeddings["Kofi_Annan"]
    same = [np.linalg.norm(kofi[i] - kofi[j]) for i in range(len(kofi)) for j in range(i)]
    diff = [np.linalg.norm(a - b) for a in kofi for other in PEOPLE[1:] for b in embeddings[other]]
    assert np.median(same) < 0.5 < 0.6 < min(diff)


def test_track_means_identify_the_enrolled_person_and_reject_strangers(embeddings):
    kofi = embeddings["Kofi_Annan"]
    gallery = Gallery([KnownPerson(1, "Kofi", kofi[:5])])
    person, distance = identify(gallery, kofi[5:], 0.5)
    assert person.name == "Kofi" and distance < 0.4
    for stranger in PEOPLE[1:]:
        assert identify(gallery, embeddings[stranger][:5], 0.5)[0] is None


def test_pipeline_emits_known_then_unknown_and_both_leave(embeddings, embedder):
    gallery = Gallery([KnownPerson(4, "Kofi", embeddings["Kofi_Annan"][:5])])
    config = PipelineConfig(detector=DetectorConfig(scale_factor=0.5, hog_upsample=0),
                            tracker=TrackerConfig(min_track_frames=5, leave_timeout_sec=2.0))
    pipeline = PersonDetectionPipeline(config, gallery, embedder=embedder)
    events = []
    kofi = lfw_images("Kofi_Annan")[5:]
    for k, photo in enumerate(kofi):      # five different photos: the person moves, light changes
        result = pipeline.process(frame_with(photo, 300 + 20 * k, 100, seed=k), stamp=0.1 * k)
        # Two of these photos show a second person at the edge: seen twice, never announced.
        assert 1 <= len(result.faces) <= 2 and result.timings["total"] > 0
        events += [(e, result.previews[e.track_id]) for e in result.entered]
    [(known, preview)] = events
    assert known.person.name == "Kofi" and preview.ndim == 3 and preview.shape[2] == 3
    nancy = lfw_images("Nancy_Pelosi")[:5]
    events = []
    for k, photo in enumerate(nancy):
        events += pipeline.process(frame_with(photo, 600, 150, seed=10 + k), stamp=3.0 + 0.1 * k).entered
    [unknown] = events
    assert unknown.person is None and unknown.track_id != known.track_id
    # Decided early (2 frames) when far from everybody, else after min_track_frames.
    assert unknown.face_vectors.shape in ((2, 128), (5, 128))
    left = pipeline.expire(3.0)      # Kofi last seen at 0.4 s
    assert [(e.track_id, e.person.name) for e in left] == [(known.track_id, "Kofi")]
    [gone] = pipeline.expire(6.5)
    assert gone.track_id == unknown.track_id and gone.person is None


def test_stale_images_are_skipped_before_any_work(embedder):
    pipeline = PersonDetectionPipeline(PipelineConfig(ignore_images_older_than=1.0), Gallery(), embedder=embedder)
    result = pipeline.process(frame_with(lfw_images("Kofi_Annan")[0], 100, 100), stamp=10.0, now=11.5)
    assert result.skipped and result.faces == []
    assert pipeline.process(frame_with(None, 0, 0), stamp=10.0, now=10.2).skipped is None


def test_missing_models_and_unknown_detector_raise_clear_errors(tmp_path):
    with pytest.raises(ModelError, match="missing"):
        FaceEmbedder(str(tmp_path))
    with pytest.raises(ModelError):
        create_detector(DetectorConfig(detector="haar", haar_cascade="no_such_cascade.xml"))
    with pytest.raises(ValueError):
        create_detector(DetectorConfig(detector="cnn"))


def test_recognised_face_standing_still_is_not_embedded_every_frame(embeddings, embedder):
    gallery = Gallery([KnownPerson(4, "Kofi", embeddings["Kofi_Annan"][:5])])
    config = PipelineConfig(detector=DetectorConfig(scale_factor=0.5, hog_upsample=0),
                            tracker=TrackerConfig(reembed_interval_sec=0.5, early_known_frames=0,
                                                  min_track_frames=5))
    pipeline = PersonDetectionPipeline(config, gallery, embedder=embedder)
    frame = frame_with(lfw_images("Kofi_Annan")[5], 400, 100)
    results = [pipeline.process(frame, stamp=0.1 * k) for k in range(15)]
    assert [r.embedded for r in results[:5]] == [1] * 5          # pending: every frame counts
    assert sum(r.embedded for r in results[5:]) == 2              # then once per 0.5 s (t = 0.9, 1.4)
    assert len({r.track_ids[0] for r in results}) == 1


def test_between_full_detections_faces_are_searched_only_around_tracks(embeddings, embedder):
    config = PipelineConfig(detector=DetectorConfig(scale_factor=0.5, hog_upsample=1), full_detection_interval=3,
                            tracker=TrackerConfig(early_known_frames=0, early_unknown_frames=0))
    pipeline = PersonDetectionPipeline(config, Gallery(), embedder=embedder)
    kofi, nancy = lfw_images("Kofi_Annan")[0], lfw_images("Nancy_Pelosi")[0]
    results = []
    for k in range(6):
        frame = frame_with(kofi, 200 + 15 * k, 120, zoom=1.0, seed=k)   # face ~105 px, walking right
        if k >= 1:   # Nancy steps into view far from Kofi at the second frame
            frame[300:550, 900:1150] = nancy
        results.append(pipeline.process(frame, stamp=0.1 * k))
    assert [r.full_detection for r in results] == [True, False, False, True, False, False]
    kofi_track = results[0].track_ids[0]
    for k, r in enumerate(results):
        centres = [((b.x_min + b.x_max) / 2, (b.y_min + b.y_max) / 2) for b in r.faces]
        assert any(abs(x - (325 + 15 * k)) < 30 and abs(y - 245) < 30 for x, y in centres), (k, centres)
        assert kofi_track in r.track_ids
    # Nancy is not searched for until the next full detection, then tracked like Kofi.
    assert [len(r.faces) for r in results] == [1, 1, 1, 2, 2, 2]
    assert len({tid for r in results[3:] for tid in r.track_ids}) == 2


def test_two_faces_entering_together_are_embedded_one_per_frame_nearest_decision_first(embeddings, embedder):
    gallery = Gallery([KnownPerson(4, "Kofi", embeddings["Kofi_Annan"][:5])])
    frame = frame_with(lfw_images("Kofi_Annan")[5], 50, 100, zoom=2.0)     # face ~220 px: the nearer person
    frame[250:500, 800:1050] = lfw_images("Nancy_Pelosi")[0]               # face ~110 px, a stranger
    detector = DetectorConfig(scale_factor=0.5, hog_upsample=1)

    def run(limit):
        config = PipelineConfig(detector=detector, max_embeddings_per_frame=limit)
        pipeline = PersonDetectionPipeline(config, gallery, embedder=embedder)
        results = [pipeline.process(frame, stamp=0.1 * k) for k in range(5)]
        entered = [(k, e.person.name if e.person else None) for k, r in enumerate(results) for e in r.entered]
        return results, entered

    results, entered = run(1)
    assert [len(r.faces) for r in results] == [2] * 5
    # Kofi (larger, then a pending track) is embedded in frames 0 and 1 and greeted after 2 embeddings;
    # Nancy waits, keeps id 0 until embedded, then is decided after her own 2 frames.
    assert [(r.embedded, r.deferred) for r in results[:4]] == [(1, 1), (1, 1), (1, 0), (1, 0)]
    assert entered == [(1, "Kofi"), (3, None)]
    assert 0 in results[0].track_ids and 0 not in results[2].track_ids
    # Without the limit both faces are embedded in every frame and decided together.
    results, entered = run(0)
    assert [r.embedded for r in results[:2]] == [2, 2] and sorted(entered, key=str) == [(1, "Kofi"), (1, None)]
