"""Door signs anchored to SLAM's pose-graph nodes follow the nodes when SLAM optimises (no ROS)."""

import math

import pytest

from iana_text_recognition.door_sign_fusion import DoorSignMap, FusionConfig, Sighting
from iana_text_recognition.graph_anchoring import GraphNode, PoseGraphNodes, follow, make_anchor
from iana_text_recognition.map_correction import Correction, compose


def sighting(x, y, yaw, stamp, room='5.2C'):
    return Sighting(room, ('Institut für 4D-Technologien',), x, y, 1.4, yaw, x + math.cos(yaw), y + math.sin(yaw),
                    yaw + math.pi, 0.9, stamp, 0.0)


def corridor(n=10, shift=(0.0, 0.0, 0.0)):
    """Nodes every 1 s along a corridor on the x axis, every node moved by the rigid motion `shift`."""
    return [GraphNode(i, 100.0 + i, *compose(shift, (0.5 * i, 0.0, 0.0))) for i in range(n)]


def test_nearest_in_time_picks_the_closest_stamp_on_either_side():
    graph = PoseGraphNodes(corridor())
    assert graph.nearest_in_time(103.4).id == 3
    assert graph.nearest_in_time(103.6).id == 4
    assert graph.nearest_in_time(50.0).id == 0
    assert graph.nearest_in_time(500.0).id == 9
    assert PoseGraphNodes([]).nearest_in_time(100.0) is None


def test_bad_graphs_are_rejected():
    with pytest.raises(ValueError):
        PoseGraphNodes([GraphNode(0, 1.0, float('nan'), 0.0, 0.0)])
    with pytest.raises(ValueError):
        PoseGraphNodes([GraphNode(0, 1.0, 0.0, 0.0, 0.0), GraphNode(0, 2.0, 1.0, 0.0, 0.0)])


def test_anchor_round_trip_and_rigid_follow():
    node = GraphNode(3, 103.0, 1.5, 0.0, 0.2)
    anchor = make_anchor(node, (2.0, 1.0, math.pi / 2), (2.0, 0.0, 0.0))
    sign, approach = follow(anchor, node)
    assert sign == pytest.approx((2.0, 1.0, math.pi / 2))
    assert approach[:2] == pytest.approx((2.0, 0.0))
    # The node turned by 90 deg about itself: the sign, 0.5 m ahead and 1 m to the side in the old map,
    # swings around it and keeps its distance.
    turned = GraphNode(3, 103.0, 1.5, 0.0, 0.2 + math.pi / 2)
    sign, _ = follow(anchor, turned)
    assert math.hypot(sign[0] - 1.5, sign[1]) == pytest.approx(math.hypot(0.5, 1.0))
    assert sign[:2] == pytest.approx((1.5 - 1.0, 0.5))
    assert sign[2] == pytest.approx(math.pi)


def test_signs_follow_their_own_node_after_an_optimisation():
    signs = DoorSignMap(FusionConfig(min_sightings=1, min_room_reads=1))
    signs.update_graph(PoseGraphNodes(corridor()))
    early = signs.add(sighting(1.0, 1.2, -math.pi / 2, 102.0, '5.2A'))
    late = signs.add(sighting(4.0, 1.2, -math.pi / 2, 108.0, '5.2B'))
    assert (early.anchor.node_id, late.anchor.node_id) == (2, 8)
    # A loop closure bends the corridor: the newer the node, the farther it moves (as an optimiser spreads
    # the loop's error); node 2 moves 0.04 m, node 8 0.16 m, and node 8 turns too.
    bent = [GraphNode(n.id, n.stamp, n.x, n.y + 0.02 * n.id, 0.01 * n.id) for n in corridor()]
    moved = signs.update_graph(PoseGraphNodes(bent))
    assert {s.id for s in moved} == {early.id, late.id}
    for sign, node, before in ((early, bent[2], (1.0, 1.2, -math.pi / 2)), (late, bent[8], (4.0, 1.2, -math.pi / 2))):
        old = corridor()[node.id]
        expected = compose((node.x, node.y, node.yaw), compose((-old.x, -old.y, 0.0), before))
        assert (sign.x, sign.y) == pytest.approx(expected[:2], abs=1e-9)
        assert sign.yaw == pytest.approx(expected[2], abs=1e-9)
        # The approach pose stays 1 m in front of the sign.
        assert math.hypot(sign.approach_x - sign.x, sign.approach_y - sign.y) == pytest.approx(1.0, abs=1e-9)
    assert late.y - 1.2 > early.y - 1.2 + 0.1
    # The same graph again moves nothing; the labels follow the signs.
    assert signs.update_graph(PoseGraphNodes(bent)) == []
    room = [l for l in signs.labels() if l.text == '5.2B'][0]
    assert (room.x, room.y) == pytest.approx((late.x, late.y))


def test_a_new_sighting_re_anchors_against_the_nodes_current_pose():
    signs = DoorSignMap(FusionConfig(min_sightings=1, min_room_reads=1))
    shifted = corridor(shift=(0.3, 0.0, 0.0))
    signs.update_graph(PoseGraphNodes(shifted))
    sign = signs.add(sighting(2.3, 1.2, -math.pi / 2, 104.0))
    # A second sighting later, from node 9, in the map as it is now: the anchor moves to node 9.
    signs.add(sighting(2.3, 1.2, -math.pi / 2, 109.2))
    assert sign.anchor.node_id == 9
    # Node 9 moves 0.1 m in y: the sign with it.
    moved = [GraphNode(n.id, n.stamp, n.x, n.y + (0.1 if n.id == 9 else 0.0), n.yaw) for n in shifted]
    signs.update_graph(PoseGraphNodes(moved))
    assert (sign.x, sign.y) == pytest.approx((2.3, 1.3))


def test_a_slam_reset_drops_anchors_and_keeps_the_signs_in_place():
    signs = DoorSignMap(FusionConfig(min_sightings=1, min_room_reads=1))
    signs.update_graph(PoseGraphNodes(corridor()))
    sign = signs.add(sighting(1.0, 1.2, -math.pi / 2, 103.0))
    assert signs.update_graph(PoseGraphNodes([])) == []
    assert sign.anchor is None and (sign.x, sign.y) == pytest.approx((1.0, 1.2))
    # After the reset, id 3 is another scan (another stamp): it must not carry the sign away.
    signs = DoorSignMap(FusionConfig(min_sightings=1, min_room_reads=1))
    signs.update_graph(PoseGraphNodes(corridor()))
    sign = signs.add(sighting(1.0, 1.2, -math.pi / 2, 103.0))
    reborn = [GraphNode(n.id, n.stamp + 500.0, n.x + 5.0, n.y, n.yaw) for n in corridor()]
    assert signs.update_graph(PoseGraphNodes(reborn)) == []
    assert sign.anchor is None and (sign.x, sign.y) == pytest.approx((1.0, 1.2))


def test_anchored_signs_ignore_map_odom_jumps_unanchored_ones_take_them():
    signs = DoorSignMap(FusionConfig(min_sightings=1, min_room_reads=1))
    loose = signs.add(sighting(1.0, 1.2, -math.pi / 2, 101.0, '5.2A'))  # before SLAM published a graph
    signs.update_graph(PoseGraphNodes(corridor()))
    anchored = signs.add(sighting(4.0, 1.2, -math.pi / 2, 108.0, '5.2B'))
    jump = Correction(0.3, 0.0, 0.0, 0.0, 0.0)
    assert signs.correct(jump) == [loose]
    assert loose.x == pytest.approx(1.3)
    assert anchored.x == pytest.approx(4.0)


def test_stored_signs_have_no_anchor():
    signs = DoorSignMap(FusionConfig(min_sightings=1, min_room_reads=1))
    signs.update_graph(PoseGraphNodes(corridor()))
    signs.add(sighting(1.0, 1.2, -math.pi / 2, 103.0))
    loaded = DoorSignMap.from_dict(signs.to_dict(), FusionConfig(min_sightings=1, min_room_reads=1))
    assert loaded.signs[0].anchor is None
    signs.forget_travel()
    assert signs.signs[0].anchor is None


def test_signs_moved_together_by_their_nodes_merge_and_the_merged_one_follows_its_node():
    signs = DoorSignMap(FusionConfig())
    signs.update_graph(PoseGraphNodes(corridor()))
    first = signs.add(sighting(1.0, 1.2, -math.pi / 2, 102.0))
    second = signs.add(sighting(1.8, 1.2, -math.pi / 2, 108.0))  # 0.8 m off: started as another sign
    assert len(signs.signs) == 2
    # The optimiser pulls node 8 back by 0.8 m: the second sign lands on the first and they merge.
    pulled = [GraphNode(n.id, n.stamp, n.x - (0.8 if n.id == 8 else 0.0), n.y, n.yaw) for n in corridor()]
    moved = signs.update_graph(PoseGraphNodes(pulled))
    assert len(signs.signs) == 1 and moved == [first] and first.sightings == 2
    assert (first.x, first.y) == pytest.approx((1.0, 1.2), abs=1e-6)
    assert second not in signs.signs
    # Anchored anew where it stands now: the same graph again moves nothing.
    assert signs.update_graph(PoseGraphNodes(pulled)) == []
    assert (first.x, first.y) == pytest.approx((1.0, 1.2), abs=1e-6)
