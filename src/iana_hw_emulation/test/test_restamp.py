from iana_hw_emulation.restamp import FramePairer


def test_pairs_in_either_order_with_the_first_arrival_as_stamp():
    fp = FramePairer()
    assert fp.add(100, arrival=5.0, image='img1') is None
    assert fp.add(100, arrival=5.01, info='info1') == (5.0, 'img1', 'info1')
    assert fp.add(200, arrival=6.0, info='info2') is None          # info first this time
    assert fp.add(200, arrival=6.02, image='img2') == (6.0, 'img2', 'info2')
    assert fp.dropped == 0


def test_frames_are_matched_by_source_stamp_not_by_order():
    fp = FramePairer()
    assert fp.add(1, 1.0, image='a') is None
    assert fp.add(2, 1.1, image='b') is None
    assert fp.add(2, 1.2, info='B') == (1.1, 'b', 'B')
    assert fp.add(1, 1.3, info='A') == (1.0, 'a', 'A')


def test_unmatched_halves_are_dropped_oldest_first_and_counted():
    fp = FramePairer(max_pending=2)
    for k in range(5):                       # images whose infos never come (e.g. the info topic died)
        assert fp.add(k, float(k), image=k) is None
    assert fp.dropped == 3
    assert fp.add(0, 9.0, info='late') is None      # frame 0 was dropped: a new half, no stale pairing
    assert fp.add(4, 9.1, info='I4') == (4.0, 4, 'I4')
