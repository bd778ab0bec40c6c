"""The lecture's cubic matrix forms from Python: Hermite cubics, the power basis, uniform cubic
B-splines with their subdivision, the basis matrices and bicubic patches (python/bind_cubic.cpp).
Every value is checked against one worked out by hand."""
import numpy as np
import pytest

import gestalt


def hermite():
    # Q(0) = (0, 0), Q(1) = (1, 0), Q'(0) = (1, 1), Q'(1) = (1, -1): by hand Q(t) = (t, t - t^2).
    return gestalt.HermiteCubic2((0, 0), (1, 0), (1, 1), (1, -1))


def test_hermite_points_tangents_and_geometry_matrix():
    h = hermite()
    for t in [0.0, 0.25, 0.5, 1.0]:
        assert np.allclose(h.evaluate(t), [t, t - t * t], atol=1e-15)
        assert np.allclose(h.evaluate(t, derivative=1), [1.0, 1.0 - 2.0 * t], atol=1e-15)
    assert np.allclose(h.evaluate(0.3, derivative=2), [0.0, -2.0], atol=1e-14)
    assert np.allclose(h.evaluate(0.3, derivative=3), [0.0, 0.0], atol=1e-14)
    assert np.array_equal(h.geometry, [[0, 1, 1, 1], [0, 0, 1, -1]])
    assert np.array_equal(h.p4, [1, 0]) and np.array_equal(h.r4, [1, -1])
    with pytest.raises(gestalt.InvalidInput):
        h.evaluate(0.5, derivative=4)


def test_hermite_to_bezier_and_back_and_to_power_basis():
    h = hermite()
    b = h.to_bezier()  # P2 = P1 + R1/3, P3 = P4 - R4/3
    assert np.allclose(b.control_points, [[0, 0], [1 / 3, 1 / 3], [2 / 3, 1 / 3], [1, 0]], atol=1e-16)
    back = gestalt.HermiteCubic2.from_bezier(b)
    assert np.allclose(back.geometry, h.geometry, atol=1e-15)
    p = h.to_power_basis()  # a0 = P1, a1 = R1, a2 = -3P1 + 3P4 - 2R1 - R4, a3 = 2P1 - 2P4 + R1 + R4
    assert np.allclose(p.coefficients, [[0, 0], [1, 1], [0, -1], [0, 0]], atol=1e-15)
    with pytest.raises(gestalt.InvalidInput):
        gestalt.HermiteCubic2.from_bezier(gestalt.Bezier2(np.array([[0.0, 0.0], [1.0, 1.0]])))


def test_power_basis_conversions():
    # Q(t) = (1 + 2t + 3t^2, t^3) as a cubic: Bézier points P_i = sum_j C(i,j)/C(3,j) a_j.
    p = gestalt.PowerCurve2(np.array([[1.0, 0.0], [2.0, 0.0], [3.0, 0.0], [0.0, 1.0]]))
    assert p.degree == 3
    assert np.allclose(p.evaluate(0.5), [1 + 1 + 0.75, 0.125], atol=1e-15)
    b = p.to_bezier()
    assert np.allclose(b.control_points, [[1, 0], [1 + 2 / 3, 0], [1 + 4 / 3 + 1, 0], [6, 1]], atol=1e-14)
    assert np.allclose(gestalt.PowerCurve2.from_bezier(b).coefficients, p.coefficients, atol=1e-14)
    assert np.allclose(p.evaluate(np.array([0.0, 1.0])), [[1, 0], [6, 1]], atol=1e-15)
    with pytest.raises(gestalt.InvalidInput):
        gestalt.PowerCurve3(np.zeros((0, 3)))


def test_uniform_cubic_bspline_values_and_subdivision():
    pts = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0], [6.0, 1.0]])
    c = gestalt.UniformCubicBSpline2(pts)
    assert c.segment_count == 2
    # Segment joints: (P_i + 4 P_i+1 + P_i+2) / 6; tangents (P_i+2 - P_i) / 2.
    assert np.allclose(c.evaluate(0.0), (pts[0] + 4 * pts[1] + pts[2]) / 6, atol=1e-15)
    assert np.allclose(c.evaluate(1.0), (pts[1] + 4 * pts[2] + pts[3]) / 6, atol=1e-15)
    assert np.allclose(c.evaluate(2.0), (pts[2] + 4 * pts[3] + pts[4]) / 6, atol=1e-15)
    assert np.allclose(c.evaluate(1.0, derivative=1), (pts[3] - pts[1]) / 2, atol=1e-15)
    # The lecture's five points of one segment.
    five = gestalt.UniformCubicBSpline2.subdivide_segment(*pts[:4])
    a, b, cc, d = pts[:4]
    expected = [(a + b) / 2, (a + 6 * b + cc) / 8, (b + cc) / 2, (b + 6 * cc + d) / 8, (cc + d) / 2]
    assert np.allclose(five, expected, atol=1e-15)
    # The refined curve at 2t is the old one at t.
    s = c.subdivided()
    for t in [0.0, 0.3, 1.0, 1.7, 2.0]:
        assert np.allclose(s.evaluate(2 * t), c.evaluate(t), atol=1e-14)
    b = c.to_bspline()
    assert np.allclose(b.evaluate(1.5), c.evaluate(1.5), atol=1e-14)
    with pytest.raises(gestalt.InvalidInput):
        gestalt.UniformCubicBSpline2(pts[:3])
    with pytest.raises(gestalt.InvalidInput):
        c.evaluate(2.5)


def test_basis_matrices_are_the_lecture_ones():
    assert np.array_equal(gestalt.hermite_basis_matrix(),
                          [[2, -3, 0, 1], [-2, 3, 0, 0], [1, -2, 1, 0], [1, -1, 0, 0]])
    assert np.array_equal(gestalt.bezier_basis_matrix(),
                          [[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]])
    assert np.allclose(gestalt.uniform_bspline_basis_matrix() * 6,
                       [[-1, 3, -3, 1], [3, -6, 0, 4], [-3, 3, 3, 1], [1, 0, 0, 0]], atol=1e-15)
    assert np.allclose(gestalt.bezier_basis_matrix(),
                       gestalt.hermite_from_bezier_matrix() @ gestalt.hermite_basis_matrix(), atol=1e-15)


def saddle():
    # Control points (j/3, i/3, (i/3)(j/3)) (row i along t, column j along s): Q(s, t) = (s, t, s t).
    g = np.array([[[j / 3, i / 3, (i / 3) * (j / 3)] for j in range(4)] for i in range(4)])
    return gestalt.BicubicPatch("bezier", g)


def test_bicubic_patch_values_and_derivatives():
    q = saddle()
    assert q.basis == "bezier"
    for s, t in [(0.0, 0.0), (0.3, 0.6), (1.0, 0.25)]:
        assert np.allclose(q.evaluate(s, t), [s, t, s * t], atol=1e-15)
        assert np.allclose(q.evaluate(s, t, ds=1), [1, 0, t], atol=1e-14)
        assert np.allclose(q.evaluate(s, t, dt=1), [0, 1, s], atol=1e-14)
        assert np.allclose(q.evaluate(s, t, ds=1, dt=1), [0, 0, 1], atol=1e-13)
        n = np.cross([1, 0, t], [0, 1, s])
        assert np.allclose(q.normal(s, t), n / np.linalg.norm(n), atol=1e-14)
    with pytest.raises(gestalt.InvalidInput):
        gestalt.BicubicPatch("nurbs", q.geometry)
    with pytest.raises(gestalt.InvalidInput):
        gestalt.BicubicPatch("bezier", np.zeros((4, 3, 3)))


def test_bicubic_patch_hermite_geometry_and_bspline_basis():
    q = saddle()
    h = q.in_basis("hermite")
    # Rows Q(., 0), Q(., 1), Qt(., 0), Qt(., 1); columns s = 0, s = 1, Qs at s = 0, Qs at s = 1.
    Q = lambda s, t: [s, t, s * t]
    Qs = lambda s, t: [1, 0, t]
    Qt = lambda s, t: [0, 1, s]
    expected = [[Q(0, 0), Q(1, 0), Qs(0, 0), Qs(1, 0)],
                [Q(0, 1), Q(1, 1), Qs(0, 1), Qs(1, 1)],
                [Qt(0, 0), Qt(1, 0), [0, 0, 1], [0, 0, 1]],
                [Qt(0, 1), Qt(1, 1), [0, 0, 1], [0, 0, 1]]]
    assert np.allclose(h.geometry, expected, atol=1e-14)
    b = q.in_basis("bspline")
    back = b.in_basis("bezier")
    assert np.allclose(back.geometry, q.geometry, atol=1e-13)
    assert np.allclose(b.evaluate(0.3, 0.6), [0.3, 0.6, 0.18], atol=1e-14)
    bz = q.to_bezier()
    assert np.allclose(bz.evaluate(0.3, 0.6), [0.3, 0.6, 0.18], atol=1e-15)
