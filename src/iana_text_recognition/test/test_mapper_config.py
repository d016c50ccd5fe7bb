"""The door-sign mapper's parameters: range-checked, a bad value is a logged error and the default (no ROS)."""

import os

import pytest

from iana_text_recognition.door_sign_fusion import FusionConfig
from iana_text_recognition.door_sign_geometry import GeometryConfig
from iana_text_recognition.mapper_config import checked_config
from iana_text_recognition.sign_viewpoints import ViewpointConfig


def _check(cls, values):
    errors = []
    return checked_config(cls, values, errors.append), errors


@pytest.mark.parametrize('key, bad', [
    ('min_room_reads', 0), ('min_room_reads', -1), ('min_room_reads', 1.5), ('min_room_reads', 'two'),
    ('min_room_reads', True), ('min_line_reads', -1), ('min_line_reads', float('nan')),
    ('variant_similarity', 0.0), ('variant_similarity', 1.2), ('variant_similarity', float('nan')),
    ('variant_similarity', -0.5), ('variant_similarity', None)])
def test_a_bad_fusion_value_is_logged_and_the_default_kept(key, bad):
    config, errors = _check(FusionConfig, {key: bad, 'association_radius': 0.7})
    assert getattr(config, key) == getattr(FusionConfig(), key)
    assert config.association_radius == pytest.approx(0.7)  # the good neighbour is kept
    assert len(errors) == 1 and key in errors[0] and 'default' in errors[0]


@pytest.mark.parametrize('key, bad', [
    ('max_edge_depth_step', 0.0), ('max_edge_depth_step', -0.4), ('max_edge_depth_step', float('inf')),
    ('max_edge_depth_step', '0.4'), ('min_wall_span', -1.0), ('wall_band', 0.0), ('max_wall_gap', -0.1)])
def test_a_bad_geometry_value_is_logged_and_the_default_kept(key, bad):
    config, errors = _check(GeometryConfig, {key: bad})
    assert getattr(config, key) == getattr(GeometryConfig(), key)
    assert len(errors) == 1 and key in errors[0]


def test_good_values_pass_at_their_limits_and_ints_become_floats():
    config, errors = _check(FusionConfig, {'min_room_reads': 1, 'min_line_reads': 0, 'variant_similarity': 1,
                                           'min_sightings': 3.0})
    assert errors == []
    assert (config.min_room_reads, config.min_line_reads, config.min_sightings) == (1, 0, 3)
    assert isinstance(config.variant_similarity, float) and config.variant_similarity == 1.0
    config, errors = _check(GeometryConfig, {'max_edge_depth_step': 2, 'min_wall_span': 0, 'max_wall_gap': 0})
    assert errors == [] and config.max_edge_depth_step == 2.0 and config.min_wall_span == 0.0
    assert isinstance(config.max_edge_depth_step, float)


def test_booleans_are_not_guessed_from_strings_and_unknown_keys_stay_fatal():
    config, errors = _check(ViewpointConfig, {'both_sides': 'false'})  # bool('false') would be True
    assert config.both_sides is False and len(errors) == 1
    assert _check(ViewpointConfig, {'both_sides': True})[0].both_sides is True
    with pytest.raises(ValueError):
        _check(FusionConfig, {'min_room_read': 2})  # typo
    with pytest.raises(ValueError):
        _check(FusionConfig, [('min_room_reads', 2)])


def test_the_shipped_yaml_passes_without_errors():
    yaml = pytest.importorskip('yaml')
    path = os.path.join(os.path.dirname(__file__), '..', 'config', 'door_sign_mapper.yaml')
    with open(path) as f:
        params = yaml.safe_load(f)
    for cls, key in ((GeometryConfig, 'geometry'), (FusionConfig, 'fusion'), (ViewpointConfig, 'viewpoints')):
        config, errors = _check(cls, params[key])
        assert errors == [], errors
        for name, value in params[key].items():
            assert getattr(config, name) == pytest.approx(value) if not isinstance(value, bool) else \
                getattr(config, name) is value
