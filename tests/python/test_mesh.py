"""Mesh: numpy views without copies, construction from numpy with validation, operations."""
import gc
import weakref

import numpy as np
import pytest

import gestalt


def triangle_mesh():
    return gestalt.Mesh([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]])


def test_views_have_the_documented_shapes_and_types():
    m = gestalt.box((1, 2, 3))
    p, t, ids = m.positions, m.triangles, m.face_ids
    assert p.shape == (8, 3) and p.dtype == np.float64
    assert t.shape == (12, 3) and t.dtype == np.uint32
    assert ids.shape == (12,) and ids.dtype == np.uint32
    assert m.normals.shape == (0, 3)
    assert p.flags.writeable and t.flags.writeable
    assert not p.flags.owndata and not t.flags.owndata


def test_positions_are_a_view_not_a_copy():
    # Given a mesh, when its positions are changed through numpy, then C++ sees the change.
    m = triangle_mesh()
    assert gestalt.area(m) == 0.5
    m.positions[1, 0] = 2.0
    assert gestalt.area(m) == 1.0
    p1, p2 = m.positions, m.positions
    assert np.shares_memory(p1, p2)
    p1 *= 3.0
    assert gestalt.area(m) == 9.0
    np.testing.assert_array_equal(m.bounds().max, (6, 3, 0))


def test_triangles_are_a_view_too():
    m = gestalt.box((1, 1, 1))
    assert gestalt.signed_volume(m) == pytest.approx(1.0)
    m.triangles[:] = m.triangles[:, ::-1].copy()  # reverse every triangle in place
    assert gestalt.signed_volume(m) == pytest.approx(-1.0)
    assert not gestalt.validate(m).oriented


def test_a_view_keeps_the_mesh_alive():
    m = gestalt.sphere(1.0, gestalt.Tolerance(chordal=1e-2)).mesh
    ref = weakref.ref(m) if hasattr(m, "__weakref__") else None
    p = m.positions
    expected = p.copy()
    del m
    gc.collect()
    np.testing.assert_array_equal(p, expected)  # still valid memory
    p[0, 0] += 1.0  # and still writable
    if ref is not None:
        assert ref() is not None
    del p
    gc.collect()


def test_view_of_a_temporary_mesh():
    p = gestalt.box((2, 2, 2)).positions  # the mesh has no other reference
    gc.collect()
    assert p.max() == 2.0


def test_reallocating_operations_refuse_while_a_view_is_alive():
    m = triangle_mesh()
    view = m.positions
    with pytest.raises(BufferError, match="numpy view of mesh.positions still alive"):
        m.append(triangle_mesh())
    with pytest.raises(BufferError):
        m.positions = np.zeros((4, 3))
    m.positions = view * 2.0  # same length: copied in place, the view sees it
    np.testing.assert_array_equal(view[1], (2, 0, 0))
    del view
    m.append(triangle_mesh())
    assert m.vertex_count == 6 and m.triangle_count == 2
    np.testing.assert_array_equal(m.triangles[1], (3, 4, 5))


def test_append_to_itself():
    m = gestalt.box((1, 1, 1))
    m.append(m)
    assert m.triangle_count == 24
    assert gestalt.signed_volume(m) == pytest.approx(2.0)


def test_construction_copies_and_validates():
    pos = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    m = gestalt.Mesh(pos, np.array([[0, 1, 2]], dtype=np.int32), face_ids=[7])
    pos[0, 0] = 9.0  # a copy was taken
    assert m.positions[0, 0] == 0.0
    assert list(m.face_ids) == [7]
    assert gestalt.Mesh().empty and gestalt.Mesh([], []).vertex_count == 0


@pytest.mark.parametrize(
    "positions, triangles, message",
    [
        ([[0, 0, 0]], [[0, 1, 2]], "Mesh: triangle 0 refers to vertex 1 but the mesh has 1 vertices"),
        ([[0, 0, 0]] * 3, [[0, -1, 2]], r"Mesh: triangles: index -1 at position 1 is outside \[0, 2\^32 - 1\]"),
        ([[0, 0, 0]] * 3, [[0.0, 1, 2]], "Mesh: triangles: expected an \\(F, 3\\) array of integers, got dtype float64"),
        ([[0, 0]], [[0, 0, 0]], r"Mesh: positions: expected an \(N, 3\) array of numbers, got shape \(1, 2\)"),
        ([[0, 0, 0]] * 3, [[0, 1]], r"Mesh: triangles: expected an \(F, 3\) array of integers, got shape \(1, 2\)"),
        ([[0, 0, np.nan]], [], "Mesh: vertex 0 has a NaN or Inf coordinate"),
    ],
)
def test_bad_arrays_raise_invalid_input_with_the_message(positions, triangles, message):
    with pytest.raises(gestalt.InvalidInput, match=message):
        gestalt.Mesh(positions, triangles)


def test_a_bad_index_written_through_a_view_is_caught_not_a_crash():
    m = triangle_mesh()
    m.triangles[0, 2] = 99
    with pytest.raises(ValueError, match="area: triangle 0 refers to vertex 99 but the mesh has 3 vertices"):
        gestalt.area(m)
    with pytest.raises(gestalt.InvalidInput):
        m.transformed(gestalt.Transform())


def test_transformed_flipped_copy_and_equality():
    box = gestalt.box((1, 2, 3))
    moved = box.transformed(gestalt.Transform.translate((1, 1, 1)))
    np.testing.assert_array_equal(moved.bounds().min, (1, 1, 1))
    np.testing.assert_array_equal(moved.triangles, box.triangles)
    mirrored = box.transformed(gestalt.Transform.mirror((1, 0, 0)))
    assert gestalt.signed_volume(mirrored) == pytest.approx(6.0)  # still outward
    assert gestalt.signed_volume(box.flipped()) == pytest.approx(-6.0)
    c = box.copy()
    assert c == box and c is not box
    c.positions[0, 0] = 0.5
    assert c != box


def test_setters_replace_arrays():
    m = gestalt.Mesh()
    m.positions = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    m.triangles = [[0, 2, 1]]
    m.normals = [[0, 0, -1]] * 3
    m.face_ids = [4]
    assert gestalt.area(m) == 0.5 and m.normals.shape == (3, 3) and m.face_ids[0] == 4
    m.check_indices()
    m.face_ids = [1, 2]
    with pytest.raises(gestalt.InvalidInput, match="where: 2 face ids for 1 triangles"):
        m.check_indices("where")


def test_append_keeps_optional_arrays_only_when_both_have_them():
    a, b = gestalt.box((1, 1, 1)), gestalt.box((1, 1, 1))
    a.append(b)
    assert a.face_ids.shape == (24,)
    a.append(triangle_mesh())
    assert a.face_ids.shape == (0,)


def test_simplified_stays_within_the_tolerance_and_closed():
    sphere = gestalt.sphere(1.0, 1e-3).mesh
    r = gestalt.simplify(sphere, 0.02)
    assert r.hausdorff_upper <= 0.02 and r.valid
    assert r.mesh.triangle_count < sphere.triangle_count / 4
    # independently: every vertex within the tolerance (plus the input's own 1e-3) of the exact sphere
    assert float(np.max(np.abs(np.linalg.norm(r.mesh.positions, axis=1) - 1.0))) <= 0.02 + 1e-3
    coarse = sphere.simplified(0.02)
    assert coarse.triangle_count == r.mesh.triangle_count
    assert gestalt.hausdorff(sphere, coarse).upper <= 0.02
    with pytest.raises(gestalt.InvalidInput, match="tolerance"):
        sphere.simplified(0.0)
