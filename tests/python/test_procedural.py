"""Procedural models from Python: fractal terrain, L-systems and the 3D turtle
(kernel/procedural, python/bind_procedural.cpp)."""
import math

import numpy as np
import pytest

import gestalt


def terrain(seed=5):
    return gestalt.FractalTerrain(cell_size=2.0, amplitude=0.5, roughness=0.7, seed=seed)


def test_tile_alone_equals_the_region_of_a_larger_block():
    t = terrain()
    big = t.heights(5, -8, -8, 40, 30)
    tile = t.heights(5, 3, 2, 9, 7)
    assert np.array_equal(tile, big[10:17, 11:20])
    coarse = t.heights(2, -1, -1, 5, 4)
    assert np.array_equal(coarse, big[0:32:8, 0:40:8][:4, :5])


def test_tessellate_meets_the_tolerance_at_the_smallest_level():
    t = terrain()
    r = t.tessellate((0.0, 0.0), (4.0, 2.0), gestalt.Tolerance.chordal_only(0.05))
    assert r.chordal_error <= 0.05 < t.remaining_bound(r.level - 1)
    assert r.level == t.level_for(gestalt.Tolerance.chordal_only(0.05))
    assert r.mesh.triangle_count == 2 * r.cells_x * r.cells_y
    assert 0.0 < t.measure_deviation(r, r.level + 3) <= r.chordal_error
    assert math.isclose(t.remaining_bound(0), t.displacement_bound(1) / (1 - 2 ** -0.7))


def test_block_is_a_valid_solid():
    r = terrain().tessellate_level((0.0, 0.0), (2.0, 2.0), 3, solid=True)
    assert gestalt.validate(r.mesh).valid_solid
    assert r.mesh.positions[:, 2].min() == terrain().base_default()
    with pytest.raises(gestalt.InvalidInput, match="below the lowest height"):
        terrain().tessellate_level((0.0, 0.0), (2.0, 2.0), 3, solid=True, base=5.0)
    with pytest.raises(gestalt.InvalidInput):
        gestalt.FractalTerrain(roughness=0.0)


def test_koch_curve():
    koch = gestalt.LSystem("F", {"F": "F+F--F+F"})
    assert koch.derive(1) == "F+F--F+F"
    path = gestalt.turtle(koch.derive(4), angle=60.0)
    assert path.segment_count == 4 ** 4
    assert np.allclose(path.ends[-1], [81.0, 0.0, 0.0], atol=1e-12)
    assert len(path.polylines) == 1 and path.polylines[0].shape == (257, 3)
    assert np.array_equal(gestalt.turtle("F(2)+(90)F(0.5)").ends[-1], [2.0, 0.5, 0.0])


def test_stochastic_rules_are_reproducible():
    rules = {"A": [("A[+A]", 1.0), ("A[-A]A", 1.0), ("", 0.2)]}
    a = gestalt.LSystem("A", rules, seed=3).derive(6)
    assert a == gestalt.LSystem("A", rules, seed=3).derive(6)
    assert a != gestalt.LSystem("A", rules, seed=4).derive(6)
    assert gestalt.LSystem("A", rules, seed=3).stochastic


def test_bad_words_and_limits_raise_invalid_input():
    with pytest.raises(gestalt.InvalidInput, match="position 1 is never closed"):
        gestalt.LSystem("F", {"F": "F[+F"})
    with pytest.raises(gestalt.InvalidInput, match="position 2 closes no"):
        gestalt.turtle("FF]")
    with pytest.raises(gestalt.InvalidInput, match="maxLength"):
        gestalt.LSystem("F", {"F": "FF"}).derive(40, max_length=10000)
    with pytest.raises(gestalt.InvalidInput, match="one character"):
        gestalt.LSystem("F", {"FF": "F"})


def test_tubes_meet_the_roundness_tolerance():
    path = gestalt.turtle("F[&F][^F]F", angle=30.0, width=0.2, heading=(0, 0, 1), up=(1, 0, 0))
    tubes = gestalt.turtle_tubes(path, gestalt.Tolerance.chordal_only(1e-3))
    n = 23  # the smallest n with 0.1 (1 - cos(pi / n)) <= 1e-3
    assert tubes.mesh.triangle_count == path.segment_count * (4 * n - 4)
    assert tubes.chordal_error == pytest.approx(0.1 * (1 - math.cos(math.pi / n)))
    assert gestalt.validate(tubes.mesh, self_intersections=False).closed
