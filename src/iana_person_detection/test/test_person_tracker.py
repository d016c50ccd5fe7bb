"""PersonTracker: decision after min_track_frames, enter/leave timing, identity across frames, updates."""

import numpy as np

from iana_person_detection.face_matching import Gallery, KnownPerson
from iana_person_detection.person_tracker import PersonTracker, TrackerConfig, leave_clock

RNG = np.random.default_rng(0)


def unit(seed, scale=1.0):
    v = np.random.default_rng(seed).normal(size=128)
    return (scale * v / np.linalg.norm(v)).astype(np.float32)


# Identity centres 1.0 apart from each other on average; frames scatter 0.3 around them,
# roughly as dlib embeddings of one person's frames do.
ALICE, BOB, STRANGER = unit(1), unit(2), unit(3)


def frame(centre, seed):
    return (centre + unit(1000 + seed, 0.3)).astype(np.float32)


def gallery():
    return Gallery([KnownPerson(7, "Alice", np.vstack([frame(ALICE, i) for i in range(5)])),
                    KnownPerson(9, "Bob", np.vstack([frame(BOB, 10 + i) for i in range(5)]))])


def test_known_person_entered_exactly_once_after_min_track_frames():
    tracker = PersonTracker(TrackerConfig(min_track_frames=5, early_known_frames=0, early_unknown_frames=0),
                            gallery())
    events = []
    for k in range(8):
        ids, entered = tracker.observe(0.1 * k, [frame(ALICE, 100 + k)])
        events += [(k, e) for e in entered]
    assert len(events) == 1
    k, event = events[0]
    assert k == 4 and event.person.name == "Alice" and event.face_vectors.shape == (5, 128)
    assert len({t.id for t in tracker.tracks}) == 1


def test_stranger_is_unknown_and_two_faces_keep_separate_tracks():
    tracker = PersonTracker(TrackerConfig(), gallery())
    entered, track_ids = [], set()
    for k in range(6):
        ids, events = tracker.observe(0.1 * k, [frame(STRANGER, 200 + k), frame(BOB, 300 + k)])
        entered += events
        track_ids.update(ids)
    assert len(track_ids) == 2
    names = sorted(e.person.name if e.person else "?" for e in entered)
    assert names == ["?", "Bob"]


def test_left_is_debounced_and_fires_after_the_timeout():
    tracker = PersonTracker(TrackerConfig(leave_timeout_sec=2.0), gallery())
    for k in range(5):
        tracker.observe(0.1 * k, [frame(ALICE, 400 + k)])
    # A gap of 1.5 s (missed detections, someone walking past) keeps the same track, no events.
    assert tracker.expire(1.9) == []
    ids, entered = tracker.observe(1.9, [frame(ALICE, 410)])
    assert entered == [] and len(tracker.tracks) == 1
    assert tracker.expire(3.8) == []
    [left] = tracker.expire(3.95)
    assert left.person.name == "Alice" and left.last_seen == 1.9
    assert tracker.tracks == []


def test_glimpse_shorter_than_min_track_frames_emits_nothing():
    tracker = PersonTracker(TrackerConfig(min_track_frames=5, early_unknown_frames=3), gallery())
    for k in range(2):
        _, entered = tracker.observe(0.1 * k, [frame(STRANGER, 500 + k)])
        assert entered == []
    assert tracker.expire(10.0) == []


def first_event(tracker, faces):
    """(frame index, event) of the first entered event while the faces are observed at 10 Hz."""
    for k, face in enumerate(faces):
        _, entered = tracker.observe(0.1 * k, [face])
        if entered:
            return k, entered[0]
    return None, None


def test_clear_cases_are_decided_early_and_close_ones_wait_for_min_track_frames():
    config = TrackerConfig(min_track_frames=5, early_known_frames=2, early_known_distance=0.4,
                           early_unknown_frames=3, early_unknown_distance=0.6, match_threshold=0.5,
                           same_track_distance=0.9)   # scattered frames still form one track here
    # Frames 0.3 from Alice's centre: about 0.33 from her stored mean, clearly her.
    k, event = first_event(PersonTracker(config, gallery()), [frame(ALICE, 1100 + i) for i in range(8)])
    assert k == 1 and event.person.name == "Alice" and event.distance <= 0.4
    # 0.45 off her centre (mean distance ~0.47): still Alice at 0.5, but only after 5 frames.
    close = [(ALICE + unit(1200 + i, 0.45)).astype(np.float32) for i in range(8)]
    k, event = first_event(PersonTracker(config, gallery()), close)
    assert k == 4 and event.person.name == "Alice" and 0.4 < event.distance <= 0.5
    # A stranger far from everybody: unknown after 3 frames.
    k, event = first_event(PersonTracker(config, gallery()), [frame(STRANGER, 1300 + i) for i in range(8)])
    assert k == 2 and event.person is None and event.distance >= 0.6
    # A look-alike (~0.58 from Alice's mean): not Alice, but decided only after 5 frames.
    lookalike = [(ALICE + unit(1400 + i, 0.57)).astype(np.float32) for i in range(8)]
    k, event = first_event(PersonTracker(config, gallery()), lookalike)
    assert k == 4 and event.person is None and 0.5 < event.distance < 0.6
    # Early decisions switched off: everybody waits for min_track_frames.
    late = TrackerConfig(min_track_frames=5, early_known_frames=0, early_unknown_frames=0)
    k, event = first_event(PersonTracker(late, gallery()), [frame(ALICE, 1500 + i) for i in range(8)])
    assert k == 4 and event.person.name == "Alice"


def test_unknown_at_two_frames_reports_a_clear_stranger_early_and_a_close_one_later():
    # The rule evaluated in docs/benchmarks.md: unknown at 2 frames if >= 0.55, else at min_track_frames.
    config = TrackerConfig(min_track_frames=3, early_unknown_frames=2, early_unknown_distance=0.55,
                           same_track_distance=0.9)
    k, event = first_event(PersonTracker(config, gallery()),
                           [frame(STRANGER, 1600 + i) for i in range(8)])
    assert k == 1 and event.person is None and event.distance >= 0.55
    # ~0.52 from Alice's mean: not Alice (> 0.5), but too close for an early decision.
    near = [(ALICE + unit(1700 + i, 0.50)).astype(np.float32) for i in range(8)]
    k, event = first_event(PersonTracker(config, gallery()), near)
    assert k == config.min_track_frames - 1 == 2 and event.person is None and 0.5 < event.distance < 0.55


def test_default_decides_every_track_at_two_frames_by_the_match_threshold():
    # The session-4 default (docs/benchmarks.md: 99.9 % known named, 0 % strangers named at 2 frames).
    config = TrackerConfig(same_track_distance=0.9)
    assert config.min_track_frames == 2
    near = [(ALICE + unit(1700 + i, 0.50)).astype(np.float32) for i in range(8)]
    k, event = first_event(PersonTracker(config, gallery()), near)
    assert k == 1 and event.person is None and 0.5 < event.distance < 0.55
    k, event = first_event(PersonTracker(config, gallery()), [frame(ALICE, 1800 + i) for i in range(8)])
    assert k == 1 and event.person.name == "Alice"


def test_nobody_is_decided_before_the_gallery_is_loaded():
    tracker = PersonTracker(TrackerConfig(), Gallery(), gallery_ready=False)
    for k in range(6):
        assert tracker.observe(0.1 * k, [frame(ALICE, 600 + k)])[1] == []
    tracker.gallery.replace_all(gallery().persons())
    tracker.gallery_ready = True
    [event] = tracker.observe(0.7, [frame(ALICE, 610)])[1]
    assert event.person.name == "Alice"


def test_feature_updates_are_rate_limited_and_mirror_the_cap():
    config = TrackerConfig(min_confidence_update=0.0, feature_update_interval_sec=10.0,
                           person_max_feature_vector_count=6)
    tracker = PersonTracker(config, gallery())
    for k in range(5):
        tracker.observe(float(k) * 0.1, [frame(ALICE, 700 + k)])
    tracker.observe(5.0, [frame(ALICE, 720)])      # 4.6 s after the decision: too early
    assert tracker.take_feature_updates() == []
    tracker.observe(10.5, [frame(ALICE, 721)])
    [update] = tracker.take_feature_updates()
    assert update.person_id == 7
    np.testing.assert_array_equal(update.vectors[0], frame(ALICE, 721))
    assert len(tracker.gallery.get(7).vectors) == 6


def test_low_confidence_frame_is_not_learnt():
    tracker = PersonTracker(TrackerConfig(min_confidence_update=0.99, feature_update_interval_sec=0.0), gallery())
    for k in range(8):
        tracker.observe(float(k), [frame(ALICE, 800 + k)])
    assert tracker.take_feature_updates() == []


class Box:
    def __init__(self, x0, y0, x1, y1):
        self.x_min, self.y_min, self.x_max, self.y_max = x0, y0, x1, y1


def test_a_more_different_face_in_the_same_place_continues_the_track():
    tracker = PersonTracker(TrackerConfig(same_track_distance=0.6, overlap_track_distance=0.75), gallery())
    [first], _ = tracker.observe(0.0, [ALICE], [Box(100, 100, 200, 200)])
    turned = (ALICE + unit(900, 0.68)).astype(np.float32)   # 0.68 from the track: a turned head
    [same], _ = tracker.observe(0.1, [turned], [Box(110, 105, 210, 205)])
    assert same == first
    [elsewhere], _ = tracker.observe(0.2, [(ALICE + unit(901, 0.68)).astype(np.float32)], [Box(600, 100, 700, 200)])
    assert elsewhere != first


def test_decided_face_in_place_skips_embedding_until_the_interval():
    tracker = PersonTracker(TrackerConfig(reembed_interval_sec=0.5, min_reuse_overlap=0.5), gallery())
    here, there = Box(100, 100, 200, 200), Box(400, 100, 500, 200)
    assert tracker.claim_without_embedding(0.0, [here]) == [None]     # nothing decided yet
    for k in range(5):
        ids, _ = tracker.observe(0.1 * k, [frame(ALICE, 900 + k)], [here])
    [track_id] = ids
    assert tracker.claim_without_embedding(0.5, [Box(105, 100, 205, 200), there]) == [track_id, None]
    assert tracker.tracks[0].last_seen == 0.5
    assert tracker.claim_without_embedding(0.95, [here]) == [None]    # 0.55 s since the last embedding


def test_leave_clock_follows_image_stamps_while_frames_come_and_the_clock_when_they_stop():
    assert leave_clock(100.0, None, None, 5.0) == (100.0, False)          # no image yet
    assert leave_clock(100.0, 98.0, 95.5, 5.0) == (95.5, False)           # slow processing: stamps rule
    assert leave_clock(110.0, 98.0, 95.5, 5.0) == (110.0, True)           # camera stopped
    tracker = PersonTracker(TrackerConfig(leave_timeout_sec=5.0), gallery())
    for k in range(5):
        tracker.observe(90.0 + 0.1 * k, [frame(ALICE, 950 + k)])
    assert tracker.expire(leave_clock(97.0, 96.0, 94.0, 5.0)[0]) == []     # last frame at 94 s still recent
    [left] = tracker.expire(leave_clock(102.0, 96.0, 94.0, 5.0)[0])        # nothing processed for 6 s
    assert left.person.name == "Alice"


def test_person_enrolled_while_in_view_is_named_at_the_next_embedding():
    # Carol is in view, unknown; then she is enrolled (the gallery reloaded with her).
    carol = unit(4)
    tracker = PersonTracker(TrackerConfig(), gallery())
    events = []
    for k in range(3):
        events += tracker.observe(0.1 * k, [frame(carol, 1800 + k)])[1]
    [unknown] = events
    assert unknown.person is None
    assert tracker.take_relabelled() == []
    # An unchanged reload (same people, same vectors) re-decides nothing.
    version = tracker.gallery.version
    tracker.gallery.replace_all(gallery().persons())
    assert tracker.gallery.version == version
    enrolled = gallery().persons() + [KnownPerson(11, "Carol", np.vstack([frame(carol, 1900 + i) for i in range(5)]))]
    tracker.gallery.replace_all(enrolled)
    assert tracker.gallery.version == version + 1
    ids, [named] = tracker.observe(0.3, [frame(carol, 1803)])
    assert named.person.name == "Carol" and named.track_id == unknown.track_id == ids[0]
    [left] = tracker.take_relabelled()
    assert left.track_id == unknown.track_id and left.person is None
    # Once: further frames neither re-announce her nor report the unknown track again.
    for k in range(4, 8):
        assert tracker.observe(0.1 * k, [frame(carol, 1800 + k)])[1] == []
    assert tracker.take_relabelled() == []
    # When she leaves, it is Carol who leaves.
    [gone] = tracker.expire(20.0)
    assert gone.person.name == "Carol"


def test_stranger_stays_unknown_when_somebody_else_is_enrolled():
    tracker = PersonTracker(TrackerConfig(), gallery())
    events = []
    for k in range(3):
        events += tracker.observe(0.1 * k, [frame(STRANGER, 2000 + k)])[1]
    assert [e.person for e in events] == [None]
    carol = unit(4)
    tracker.gallery.replace_all(gallery().persons() + [KnownPerson(11, "Carol", np.vstack([frame(carol, 2100)]))])
    for k in range(3, 8):
        assert tracker.observe(0.1 * k, [frame(STRANGER, 2000 + k)])[1] == []
    assert tracker.take_relabelled() == []
