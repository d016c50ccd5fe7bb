"""The PROTOCOL.md example frames against the Python codec and the firmware's C codec."""
import os
import re
import subprocess

import pytest

from iana_camera_pan_tilt import protocol as p

from iana_camera_pan_tilt.firmware_sim import binary


def firmware_dir():
    d = os.environ.get('PAN_TILT_FIRMWARE_DIR')
    if d:
        return d
    here = os.path.dirname(os.path.realpath(__file__))
    return os.path.normpath(os.path.join(here, '..', '..', '..', 'firmware', 'pan_tilt'))


def load_vectors():
    with open(os.path.join(firmware_dir(), 'PROTOCOL.md'), encoding='utf-8') as f:
        text = f.read()
    vectors = {}
    for m in re.finditer(r'^vector (\S+)\s+((?:[0-9a-f]{2} )+[0-9a-f]{2})\s', text, re.M):
        vectors[m.group(1)] = bytes.fromhex(m.group(2))
    return vectors


VECTORS = load_vectors()
DEFAULT = p.Config(0, 18000, 0, 18000, 10000, 1000, 100)

# What each documented frame means, built with the Python encoder.
MEANING = {
    'set_goal_home': p.set_goal(7, 9000, 9000),
    'set_goal_pan0_tilt180': p.set_goal(8, 0, 18000),
    'get_state': p.get_state(1),
    'set_config_default': p.set_config(2, DEFAULT),
    'get_config': p.get_config(3),
    'ack_set_goal': p.encode(p.ACK, 7, bytes([p.SET_GOAL, 0])),
    'ack_set_goal_clamped': p.encode(p.ACK, 9, bytes([p.SET_GOAL, p.ACK_CLAMPED])),
    'nak_crc': p.encode(p.NAK, 0, bytes([0, p.ERR_CRC])),
    'nak_version': p.encode(p.NAK, 5, bytes([p.GET_STATE, p.ERR_VERSION])),
    'state_boot': p.encode(p.STATE, 0, p.State(9000, 9000, 9000, 9000, p.STATE_NO_GOAL, 0).pack()),
    'state_moving': p.encode(p.STATE, 1, p.State(4500, 9000, 0, 18000, p.STATE_MOVING, 2).pack()),
    'config_default': p.encode(p.CONFIG, 3, DEFAULT.pack()),
    'get_state_v2': p.encode(p.GET_STATE, 5, version=2),
}


def codec_tool(*args):
    out = subprocess.run([binary('pan_tilt_codec')] + list(args), capture_output=True, text=True, check=True)
    return out.stdout.strip()


def test_protocol_md_documents_every_vector():
    assert set(VECTORS) == set(MEANING)


def test_crc_check_values():
    assert p.crc16(b'123456789') == 0x29B1
    assert codec_tool('crc', *['%02x' % b for b in b'123456789']) == '29b1'


@pytest.mark.parametrize('name', sorted(MEANING))
def test_python_encoder_matches_vector(name):
    assert MEANING[name] == VECTORS[name]


@pytest.mark.parametrize('name', sorted(n for n in MEANING if not n.endswith('_v2')))  # C writes only v1
def test_c_encoder_matches_vector(name):
    frame = p.Decoder().feed(VECTORS[name])[0]
    hex_args = ['%02x' % frame.type, '%02x' % frame.seq] + ['%02x' % b for b in frame.payload]
    assert bytes.fromhex(codec_tool('encode', *hex_args)) == VECTORS[name]


@pytest.mark.parametrize('name', sorted(MEANING))
def test_both_decoders_agree_on_vector(name):
    (frame,) = p.Decoder().feed(VECTORS[name])
    line = codec_tool('decode', *['%02x' % b for b in VECTORS[name]])
    expected = 'frame %02x %02x %02x' % (frame.type, frame.seq, frame.version)
    expected += ''.join(' %02x' % b for b in frame.payload)
    assert line == expected


def test_state_and_config_fields():
    (f,) = p.Decoder().feed(VECTORS['state_moving'])
    s = p.State.unpack(f.payload)
    assert (s.pan_cur, s.tilt_cur, s.pan_goal, s.tilt_goal) == (4500, 9000, 0, 18000)
    assert s.flags == p.STATE_MOVING and s.rx_errors == 2
    (f,) = p.Decoder().feed(VECTORS['config_default'])
    assert p.Config.unpack(f.payload) == DEFAULT


def test_every_single_and_double_bit_flip_is_rejected():
    for name, frame in VECTORS.items():
        n_bits = 8 * (len(frame) - 1)  # START excluded: a damaged START just hides the frame
        for i in range(n_bits):
            for j in range(i, n_bits):
                damaged = bytearray(frame)
                damaged[1 + i // 8] ^= 1 << (i % 8)
                if j != i:
                    damaged[1 + j // 8] ^= 1 << (j % 8)
                events = p.Decoder().feed(bytes(damaged))
                assert not any(isinstance(e, p.Frame) for e in events), (name, i, j)


def test_resync_finds_frame_hidden_in_garbage_and_in_a_broken_frame():
    good = VECTORS['set_goal_home']
    truncated = VECTORS['get_state'][:-1]
    stream = b'\x00\xa5\xff' + truncated + good + b'\xa5\x30' + VECTORS['get_config']
    events = p.Decoder().feed(stream)
    frames = [e for e in events if isinstance(e, p.Frame)]
    assert [f.type for f in frames] == [p.SET_GOAL, p.GET_CONFIG]
    assert p.ERR_LENGTH in events
    c_lines = codec_tool('decode', *['%02x' % b for b in stream]).splitlines()
    assert [ln for ln in c_lines if ln.startswith('frame')] == [
        'frame 01 07 01 28 23 28 23', 'frame 04 03 01']


def test_byte_by_byte_feeding_gives_the_same_frames():
    stream = b''.join(VECTORS[n] for n in sorted(VECTORS))
    whole = p.Decoder().feed(stream)
    split = []
    d = p.Decoder()
    for b in stream:
        split.extend(d.feed(bytes([b])))
    assert whole == split and len(whole) == len(VECTORS)


def test_config_validity():
    assert DEFAULT.valid()
    assert not p.Config(9000, 100, 0, 18000, 1, 0, 0).valid()
    assert not p.Config(0, 18001, 0, 18000, 1, 0, 0).valid()
    assert not p.Config(0, 18000, 0, 18000, 0, 0, 0).valid()


def test_oversized_payload_is_refused():
    with pytest.raises(ValueError):
        p.encode(p.SET_GOAL, 1, bytes(p.MAX_PAYLOAD + 1))
