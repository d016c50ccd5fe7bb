"""Small worlds for unit tests."""
from iana_sim.world_loader import parse_world


def box_room(extra='', size=4.0, start='[2.0, 2.0, 0.0]'):
    """A square room [0, size]^2 with opaque walls; extra is appended YAML."""
    text = """
name: box
start: %s
walls:
  - points: [[0, 0], [%f, 0], [%f, %f], [0, %f]]
    closed: true
""" % (start, size, size, size, size)
    return parse_world(text + extra)
