"""Transform algebra, TransformStack, BBox and Tolerance through the Python module."""
import math

import numpy as np
import pytest

import gestalt
from gestalt import Transform

Z = (0.0, 0.0, 1.0)


def test_identity_and_matrix_is_a_4x4_numpy_copy():
    t = Transform()
    assert t.is_identity()
    m = t.matrix
    assert isinstance(m, np.ndarray) and m.shape == (4, 4)
    m[0, 3] = 5.0  # a copy: the transform does not change
    assert t.is_identity()


def test_composition_applies_the_right_operand_first():
    # Given a translation and a scale, when composed, then (a * b) applies b first, like C++.
    a = Transform.translate((1, 2, 3))
    b = Transform.scale(2.0)
    p = np.array([1.0, 1.0, 1.0])
    np.testing.assert_array_equal((a * b).point(p), a.point(b.point(p)))
    np.testing.assert_array_equal((a * b).point(p), [3.0, 4.0, 5.0])
    np.testing.assert_array_equal((b * a).point(p), [4.0, 6.0, 8.0])
    assert (a @ b) == (a * b)


def test_rotations():
    r = Transform.rotate_degrees(90, Z)
    np.testing.assert_allclose(r.point((1, 0, 0)), (0, 1, 0), atol=1e-15)
    np.testing.assert_allclose(Transform.rotate(math.pi / 2, Z).matrix, r.matrix, atol=1e-15)
    about = Transform.rotate_about(math.pi, (1, 1, 0), Z)
    np.testing.assert_allclose(about.point((1, 1, 5)), (1, 1, 5), atol=1e-15)
    np.testing.assert_allclose(about.point((2, 1, 0)), (0, 1, 0), atol=1e-15)


def test_inverse_and_from_matrix():
    t = Transform.translate((1, -2, 3)) * Transform.rotate(0.3, (1, 2, 3)) * Transform.scale((2, 3, 4))
    np.testing.assert_allclose((t * t.inverse()).matrix, np.eye(4), atol=1e-14)
    np.testing.assert_allclose(t.inverse().matrix, t.inverse_matrix, atol=0)
    u = Transform.from_matrix(t.matrix)
    np.testing.assert_allclose(u.matrix, t.matrix, atol=0)
    np.testing.assert_allclose(u.inverse_matrix, np.linalg.inv(t.matrix), atol=1e-14)


def test_points_vectors_normals_on_single_vectors_and_arrays():
    t = Transform.translate((1, 0, 0)) * Transform.scale((1, 2, 1))
    pts = np.array([[0.0, 0, 0], [1, 1, 1], [2, -1, 3]])
    out = t.point(pts)
    assert out.shape == (3, 3)
    for row, p in zip(out, pts):
        np.testing.assert_array_equal(row, t.point(p))
    np.testing.assert_array_equal(t.vector((1, 1, 1)), (1, 2, 1))  # no translation
    # A normal stays perpendicular to a tangent under non-uniform scale.
    tangent, normal = np.array([1.0, 1.0, 0.0]), np.array([1.0, -1.0, 0.0])
    assert abs(t.vector(tangent) @ t.normal(normal)) < 1e-15
    assert t.normal(np.tile(normal, (4, 1))).shape == (4, 3)


def test_mirror_swaps_handedness():
    m = Transform.mirror((1, 0, 0))
    assert m.swaps_handedness()
    np.testing.assert_array_equal(m.point((2, 3, 4)), (-2, 3, 4))
    assert not Transform.rotate(1.0, Z).swaps_handedness()


def test_bad_arguments_raise_invalid_input():
    with pytest.raises(gestalt.InvalidInput):
        Transform.rotate(1.0, (0, 0, 0))
    with pytest.raises(gestalt.InvalidInput):
        Transform.scale((1, 0, 1))
    with pytest.raises(gestalt.InvalidInput):
        Transform.from_matrix(np.zeros((4, 4)))
    with pytest.raises(gestalt.InvalidInput, match=r"Transform.point: expected a 3-vector or an \(N, 3\) array"):
        Transform().point(np.zeros((2, 4)))
    with pytest.raises(TypeError):
        Transform.translate((1, 2))  # not a 3-vector: pybind11 refuses the call


def test_stack_push_pop_and_context_manager():
    # Given a stack, when a block is pushed, then its transforms do not leak into what follows.
    s = gestalt.TransformStack()
    s.translate((1, 0, 0))
    before = s.top
    with s.pushed() as same:
        assert same is s and s.depth == 1
        s.scale((2, 2, 2))
        s.rotate_degrees(90, Z)
        np.testing.assert_allclose(s.top.point((1, 0, 0)), (1, 2, 0), atol=1e-15)
    assert s.depth == 0 and s.top == before
    s.push()
    s.apply(Transform.translate((0, 1, 0)))
    s.pop()
    assert s.top == before
    with pytest.raises(gestalt.InvalidInput, match="TransformStack::Pop: more pops than pushes"):
        s.pop()


def test_stack_post_multiplies_like_opengl():
    s = gestalt.TransformStack()
    s.translate((0, 0.5, 0))
    s.scale((0.02, 1.0, 0.02))
    assert s.top == Transform.translate((0, 0.5, 0)) * Transform.scale((0.02, 1.0, 0.02))
    top = s.top
    s.load_identity()
    assert s.top.is_identity() and not top.is_identity()  # top is a copy


def test_pushed_restores_on_exception_and_refuses_unbalanced_blocks():
    s = gestalt.TransformStack()
    with pytest.raises(RuntimeError, match="boom"):
        with s.pushed():
            s.translate((1, 2, 3))
            raise RuntimeError("boom")
    assert s.depth == 0 and s.top.is_identity()
    with pytest.raises(gestalt.InvalidInput, match="unbalanced"):
        with s.pushed():
            s.push()
    assert s.depth == 0


def test_bbox():
    b = gestalt.BBox()
    assert b.empty and b.diagonal == 0.0
    b.add((1, 2, 3))
    b.add((-1, 0, 5))
    np.testing.assert_array_equal(b.min, (-1, 0, 3))
    np.testing.assert_array_equal(b.max, (1, 2, 5))
    np.testing.assert_array_equal(b.size, (2, 2, 2))
    np.testing.assert_array_equal(b.center, (0, 1, 4))
    assert b.contains((0, 1, 4)) and not b.contains((0, 1, 6))
    assert b.overlaps(gestalt.BBox((1, 2, 5), (9, 9, 9)))
    assert not b.overlaps(gestalt.BBox((1.5, 2, 5), (9, 9, 9)))


def test_tolerance_keywords():
    t = gestalt.Tolerance(chordal=1e-2, angle=0.1)
    assert (t.chordal, t.angle) == (1e-2, 0.1)
    assert gestalt.Tolerance().chordal == 1e-3 and gestalt.Tolerance().angle == pytest.approx(math.pi / 6)
    c = gestalt.Tolerance.chordal_only(1e-4)
    assert (c.chordal, c.angle) == (1e-4, 0.0)
    with pytest.raises(TypeError):
        gestalt.Tolerance(chordl=1e-2)  # a typo is an error, not a silent default
    with pytest.raises(gestalt.InvalidInput, match="tolerance.chordal must be a positive finite length"):
        gestalt.Tolerance(chordal=-1.0).check()


def test_exception_hierarchy():
    assert issubclass(gestalt.InvalidInput, gestalt.Error) and issubclass(gestalt.InvalidInput, ValueError)
    assert issubclass(gestalt.ParseError, gestalt.Error) and issubclass(gestalt.GeometryError, gestalt.Error)
    assert issubclass(gestalt.Error, Exception) and not issubclass(gestalt.Error, ValueError)


def _public(obj):
    return [n for n in dir(obj) if not n.startswith("_")]


def test_everything_public_has_a_docstring():
    missing = []
    for name in _public(gestalt):
        item = getattr(gestalt, name)
        if not (item.__doc__ or "").strip():
            missing.append(name)
        if isinstance(item, type) and not issubclass(item, BaseException):
            for member in _public(item):
                if not (getattr(item, member).__doc__ or "").strip():
                    missing.append(f"{name}.{member}")
    assert missing == []
