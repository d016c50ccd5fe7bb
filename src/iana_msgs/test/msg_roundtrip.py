#!/usr/bin/env python3
"""Rostest node: every iana_msgs type survives a trip Python -> C++ -> Python unchanged.

Each message is filled with distinct non-default values in every field (recursively), published on
in/<Type>, deserialised and republished by the C++ node msg_echo_cpp, and compared on out/<Type>.
"""
import inspect
import threading
import unittest

import genpy
import rospy
import rostest
from std_msgs.msg import String

import iana_msgs.msg
import iana_msgs.srv

PRIMITIVE_VALUES = {
    'bool': True, 'int8': -8, 'uint8': 200, 'int16': -1600, 'uint16': 60000, 'int32': -320000,
    'uint32': 4000000000, 'int64': -6400000000, 'uint64': 12800000000, 'float32': 1.5,
    'float64': -2.25, 'string': 'Institut für 4D-Technologien', 'char': 65, 'byte': 66,
}


def _fill(msg, depth=0):
    """Sets every field of msg to a non-default value; returns msg."""
    for name, slot_type in zip(msg.__slots__, msg._slot_types):
        setattr(msg, name, _value_for(slot_type, depth))
    return msg


def _value_for(slot_type, depth):
    base, is_array, length = _parse(slot_type)
    if is_array:
        count = length if length is not None else 2
        if base in ('uint8', 'char'):
            return bytes(range(1, count + 1))
        return [_value_for(base, depth + 1) for _ in range(count)]
    if base in PRIMITIVE_VALUES:
        return PRIMITIVE_VALUES[base]
    if base == 'time':
        return rospy.Time(1700000000, 123456789)
    if base == 'duration':
        return rospy.Duration(90, 5)
    if base == 'Header':
        base = 'std_msgs/Header'
    cls = genpy.message.get_message_class(base)
    return _fill(cls(), depth + 1)


def _parse(slot_type):
    if slot_type.endswith(']'):
        base, rest = slot_type[:-1].split('[')
        return base, True, int(rest) if rest else None
    return slot_type, False, None


def _without_top_seq(msg):
    # rospy's publisher numbers the top-level header itself; that field is not part of the payload.
    if 'header' in msg.__slots__ and hasattr(msg.header, 'seq'):
        msg.header.seq = 0
    return msg


def all_message_classes():
    return {name: cls for name, cls in inspect.getmembers(iana_msgs.msg, inspect.isclass)
            if issubclass(cls, genpy.Message)}


class TestRoundTrip(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.echo_types = rospy.wait_for_message('echo_types', String, timeout=30).data.split()

    def test_cpp_node_covers_every_type(self):
        self.assertEqual(sorted(self.echo_types), sorted(all_message_classes()))
        self.assertGreaterEqual(len(self.echo_types), 25)

    def test_every_type_round_trips(self):
        failures = []
        for name, cls in sorted(all_message_classes().items()):
            sent = _fill(cls())
            got = []
            event = threading.Event()
            sub = rospy.Subscriber('out/' + name, cls, lambda m: (got.append(m), event.set()))
            pub = rospy.Publisher('in/' + name, cls, queue_size=1, latch=True)
            pub.publish(sent)
            if not event.wait(15.0):
                failures.append('%s: no echo' % name)
            elif _without_top_seq(got[-1]) != _without_top_seq(sent):
                failures.append('%s: echo differs:\n%s\n!=\n%s' % (name, got[-1], sent))
            sub.unregister()
            pub.unregister()
        self.assertEqual(failures, [])

    def test_services(self):
        rospy.wait_for_service('add_person', timeout=30)
        add = rospy.ServiceProxy('add_person', iana_msgs.srv.AddPerson)
        vec = iana_msgs.msg.FaceVector(vector=[0.5] * 128)
        res = add(name='Anna Beispiel', face_vectors=[vec])
        self.assertTrue(res.success)
        self.assertEqual(res.person.id, 42)
        self.assertEqual(res.person.name, 'Anna Beispiel')
        self.assertAlmostEqual(res.person.face_vectors[0].vector[127], 0.5)

        persons = rospy.ServiceProxy('get_all_persons', iana_msgs.srv.GetAllPersons)().persons
        self.assertEqual([p.name for p in persons], ['Jürg Müller'])
        self.assertEqual(len(persons[0].face_vectors[0].vector), 128)

        update = rospy.ServiceProxy('update_person_features', iana_msgs.srv.UpdatePersonFeatures)
        self.assertTrue(update(person_id=42, face_vectors=[vec]).success)
        bad = update(person_id=9, face_vectors=[vec])
        self.assertFalse(bad.success)
        self.assertEqual(bad.message, 'unknown person_id')


if __name__ == '__main__':
    rospy.init_node('msg_roundtrip')
    rostest.rosrun('iana_msgs', 'msg_roundtrip', TestRoundTrip)
