"""Curves from Python: Bézier, B-spline, NURBS, exact conics, interpolation, arc length,
closest point and tessellation with a proven bound (kernel/curve, python/bind_curve.cpp)."""
import math

import numpy as np
import pytest

import gestalt


def test_bezier_split_reproduces_both_halves():
    # Given a degree-5 Bézier in 3D, when split at t = 0.3,
    rng = np.random.default_rng(7)
    curve = gestalt.Bezier3(rng.uniform(-1, 1, (6, 3)))
    left, right = curve.split(0.3)
    # then each half traces its part of the curve.
    s = np.linspace(0, 1, 11)
    np.testing.assert_allclose(left.evaluate(s), curve.evaluate(0.3 * s), atol=1e-14)
    np.testing.assert_allclose(right.evaluate(s), curve.evaluate(0.3 + 0.7 * s), atol=1e-14)
    assert curve.degree == 5 and left.degree == 5


def test_bezier_elevation_and_derivative():
    # Given a cubic, degree elevation leaves it unchanged and the hodograph is its derivative.
    curve = gestalt.bezier([[0, 0], [1, 2], [3, 2], [4, 0]])
    assert isinstance(curve, gestalt.Bezier2)
    up = curve.elevated()
    assert up.degree == 4
    t = np.linspace(0, 1, 9)
    np.testing.assert_allclose(up.evaluate(t), curve.evaluate(t), atol=1e-14)
    np.testing.assert_allclose(curve.hodograph().evaluate(0.4), curve.derivative(0.4), atol=1e-13)
    np.testing.assert_allclose(curve.derivative(0.0), [3.0, 6.0])  # 3 (P1 - P0)
    lo, hi = curve.control_bounds()
    np.testing.assert_array_equal(lo, [0, 0])
    np.testing.assert_array_equal(hi, [4, 2])


def test_bezier_any_degree_and_bernstein_partition_of_unity():
    curve = gestalt.Bezier2([[i, (-1) ** i] for i in range(21)])  # degree 20
    assert curve.degree == 20
    assert sum(gestalt.bernstein_basis(20, 0.37)) == pytest.approx(1.0, abs=1e-14)
    np.testing.assert_allclose(curve.evaluate(1.0), [20, 1])


def test_bspline_knot_insertion_leaves_the_curve_unchanged():
    # Given a clamped cubic B-spline, when knots are inserted,
    pts = [[0, 0, 0], [1, 2, 0], [2, -1, 1], [3, 3, 0], [4, 0, 2], [5, 1, 0]]
    curve = gestalt.BSpline3.clamped(3, pts)
    refined = curve.insert_knot(0.4).insert_knot(0.5, 2)
    # then the control polygon grows and the curve does not change.
    assert len(refined.control_points) == len(pts) + 3
    u = np.linspace(0, 1, 41)
    np.testing.assert_allclose(refined.evaluate(u), curve.evaluate(u), atol=1e-14)
    np.testing.assert_allclose(curve.evaluate(0.0), pts[0])
    np.testing.assert_allclose(curve.evaluate(1.0), pts[-1])
    assert curve.domain == (0.0, 1.0)
    pieces = curve.bezier_pieces()
    assert len(pieces) == 3 and pieces[0][1] == 0.0


def test_bspline_refuses_a_decreasing_knot_vector():
    with pytest.raises(gestalt.InvalidInput):
        gestalt.BSpline2(1, [[0, 0], [1, 0], [2, 1]], [0, 0, 0.7, 0.5, 1])


def test_exact_circle_radius():
    # Given the exact NURBS circle of radius 3, every point is at distance 3 within 1e-14 r.
    c = gestalt.circle((1.0, -2.0), 3.0)
    pts = c.evaluate(np.linspace(*c.domain, 1001))
    r = np.hypot(pts[:, 0] - 1.0, pts[:, 1] + 2.0)
    assert np.max(np.abs(r - 3.0)) <= 1e-14 * 3.0 * 4  # a few ulps of the coordinates
    assert c.arc_length() == pytest.approx(6 * math.pi, rel=1e-12)
    assert c.degree == 2


def test_circular_arc_and_ellipse():
    arc = gestalt.circular_arc((0, 0), 2.0, 0.0, math.pi / 3)
    np.testing.assert_allclose(arc.evaluate(1.0), [1.0, math.sqrt(3)], atol=1e-14)
    assert arc.arc_length() == pytest.approx(2 * math.pi / 3, rel=1e-12)
    e = gestalt.ellipse((0, 0, 1), (2, 0, 0), (0, 0.5, 0))
    assert isinstance(e, gestalt.Nurbs3)
    p = e.evaluate(np.linspace(0, 1, 101))
    np.testing.assert_allclose((p[:, 0] / 2) ** 2 + (p[:, 1] / 0.5) ** 2, 1.0, atol=1e-14)
    np.testing.assert_allclose(p[:, 2], 1.0)


def test_interpolants_pass_through_their_points():
    pts = np.array([[0, 0], [1, 2], [3, 3], [4, 1], [6, 0]], dtype=float)
    c1 = gestalt.interpolate_c1_bezier(pts)
    assert c1.segment_count == 4
    np.testing.assert_allclose(c1.evaluate(np.arange(5.0)), pts, atol=1e-14)
    # C1: equal first derivatives at the inner breaks.
    for i in range(1, 4):
        np.testing.assert_allclose(c1.derivative_at_break(i, -1, 1), c1.derivative_at_break(i, 1, 1), atol=1e-12)
    c2 = gestalt.interpolate_cubic_spline(pts)
    np.testing.assert_allclose(c2.evaluate(np.array(c2.breaks)), pts, atol=1e-13)
    for i in range(1, 4):
        np.testing.assert_allclose(c2.derivative_at_break(i, -1, 2), c2.derivative_at_break(i, 1, 2), atol=1e-11)
    np.testing.assert_allclose(c2.derivative(c2.start, 2), [0, 0], atol=1e-12)  # natural end
    clamped = gestalt.interpolate_cubic_spline(pts, end="clamped", parameters="uniform",
                                               start_tangent=(1, 0), end_tangent=(0, -1))
    np.testing.assert_allclose(clamped.derivative(clamped.start), [1, 0], atol=1e-12)
    with pytest.raises(gestalt.InvalidInput):
        gestalt.interpolate_cubic_spline(pts, end="clamped")


def test_closest_point_on_a_circle():
    c = gestalt.circle((0, 0), 1.0)
    u, p, d = c.closest_point((3.0, 4.0))
    np.testing.assert_allclose(p, [0.6, 0.8], atol=1e-12)
    assert d == pytest.approx(4.0, abs=1e-12)
    np.testing.assert_allclose(c.evaluate(u), p, atol=1e-12)


def test_tessellation_stays_within_its_stated_bound():
    # Given a circle tessellated to 1e-3, the polyline's bound is <= 1e-3 and holds densely.
    c = gestalt.circle((0, 0), 2.0)
    tol = gestalt.Tolerance.chordal_only(1e-3)
    pts, bound = c.tessellate(tol)
    assert 0 < bound <= 1e-3
    assert pts.shape[1] == 2
    np.testing.assert_allclose(pts[0], pts[-1], atol=1e-15)
    # The chords' midpoints are inside the circle by at most the bound.
    mid = 0.5 * (pts[1:] + pts[:-1])
    gap = 2.0 - np.hypot(mid[:, 0], mid[:, 1])
    assert gap.max() <= bound * (1 + 1e-9)
    # A conic bound: r (1 - cos(th/2)) with ~half the hull bound's segments.
    assert len(pts) - 1 == pytest.approx(math.pi / math.acos(1 - 1e-3 / 2.0), rel=0.3)
    params = c.tessellate_parameters(tol)
    assert len(params) == len(pts)


def test_nurbs_projective_invariance_and_all_weights_one():
    b = gestalt.BSpline2.clamped(2, [[0, 0], [1, 1], [2, 0], [3, 1]])
    n = gestalt.Nurbs2.from_bspline(b)
    u = np.linspace(0, 1, 13)
    np.testing.assert_allclose(n.evaluate(u), b.evaluate(u), atol=1e-15)
    m = np.array([[1.0, 0.2, 0.0], [0.0, 1.0, 0.5], [0.05, 0.1, 1.0]])
    image = n.projectively_transformed(m)
    for t in u:
        x = m @ np.append(n.evaluate(t), 1.0)
        np.testing.assert_allclose(image.evaluate(t), x[:2] / x[2], atol=1e-13)
    with pytest.raises(gestalt.InvalidInput):
        gestalt.Nurbs2(1, [[0, 0], [1, 0]], [1.0, 0.0], [0, 0, 1, 1])
