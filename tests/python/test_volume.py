"""Octrees, voxel grids and level sets (kernel/volume) from Python, against exact values."""
import math

import numpy as np
import pytest

import gestalt


def box_at(lo, hi):
    size = [h - l for l, h in zip(lo, hi)]
    return gestalt.box(size).transformed(gestalt.Transform.translate(lo))


def test_octree_bounds_bracket_the_exact_box_volume_and_converge():
    # Given a box of exact volume 0.126 off the lattice, the bounds bracket it and close in.
    mesh = box_at([0.1, 0.2, 0.3], [0.7, 0.9, 0.6])
    gaps = []
    for depth in (3, 4, 5):
        t = gestalt.Octree.from_mesh(mesh, [0, 0, 0], 1.0, depth)
        inner, outer = t.volume_bounds
        assert inner <= 0.126 <= outer
        gaps.append(outer - inner)
    assert gaps[2] < 0.6 * gaps[1] < 0.36 * gaps[0]
    assert t.state_at([0.4, 0.5, 0.45]) == "full"
    assert t.state_at([0.05, 0.05, 0.05]) == "empty"
    assert t.leaf_count("partial") > 0


def test_octree_set_operations_and_voxels():
    a = gestalt.Octree.from_solid(gestalt.Solid(box_at([-1, -1, -1], [0.6, 2, 2])), [0, 0, 0], 1.0, 4)
    b = gestalt.Octree.from_mesh(box_at([0.4, -1, -1], [2, 2, 2]), [0, 0, 0], 1.0, 4)
    u = a + b
    assert u.node_count == 1 and u.volume_bounds == (1.0, 1.0)  # 8 full children collapsed
    i = a & b
    inner, outer = i.volume_bounds
    assert inner <= 0.2 * 1.0 * 1.0 <= outer
    assert (a - a).volume_bounds[0] == 0.0
    # The voxel export agrees with the bounds and with bitwise operations.
    va, vb = a.voxels("full"), b.voxels("full")
    assert va.resolution == 16 and va.count * va.voxel_size ** 3 == pytest.approx(a.volume_bounds[0])
    assert (va & vb).count == i.voxels("full").count
    bits = va.to_numpy()
    assert bits.shape == (16, 16, 16) and bits[0, 0, 0] and not bits[15, 0, 0]
    mesh = i.full_mesh()
    assert gestalt.validate(mesh).valid_solid
    assert gestalt.signed_volume(mesh) == pytest.approx(inner)


def test_voxel_grid_boundary_of_an_edge_contact_is_a_valid_solid():
    g = gestalt.VoxelGrid([0, 0, 0], 3.0, 3)
    g.set(0, 0, 0, True)
    g.set(1, 1, 0, True)
    m = g.boundary_mesh()
    assert gestalt.validate(m).valid_solid
    assert gestalt.signed_volume(m) == pytest.approx(2.0)


def test_level_set_offset_sphere_has_radius_r_plus_d():
    sphere = gestalt.sphere(1.0, gestalt.Tolerance(chordal=1e-3)).mesh
    s = gestalt.LevelSet.from_mesh(sphere, voxel_size=0.1)
    out = s.offset(0.3).to_mesh()
    radii = np.linalg.norm(out.mesh.positions, axis=1)
    assert abs(radii.max() - 1.3) < 0.02 and abs(radii.min() - 1.3) < 0.02
    assert out.voxel_size == pytest.approx(0.1)
    assert 0.0 <= out.level_set_deviation < 0.1
    assert s.offset(-1.5).empty


def test_level_set_csg_of_two_boxes_and_bad_input():
    a = gestalt.LevelSet.from_mesh(box_at([0, 0, 0], [1, 1, 1]), tolerance=gestalt.Tolerance(chordal=0.05))
    b = gestalt.LevelSet.from_solid(gestalt.Solid(box_at([0.5, 0.25, 0.25], [1.5, 0.75, 0.75])), voxel_size=0.05)
    assert gestalt.signed_volume((a + b).to_mesh().mesh) == pytest.approx(1.125, abs=2 * 0.05 ** 2)
    assert gestalt.signed_volume((a - b).to_mesh().mesh) == pytest.approx(0.875, abs=2 * 0.05 ** 2)
    assert gestalt.signed_volume((a & b).to_mesh().mesh) == pytest.approx(0.125, abs=2 * 0.05 ** 2)
    m = gestalt.box(1.0)
    with pytest.raises(gestalt.GeometryError, match="open"):
        gestalt.LevelSet.from_mesh(gestalt.Mesh(m.positions, m.triangles[:-1]), voxel_size=0.1)
    with pytest.raises(gestalt.InvalidInput):
        gestalt.LevelSet.from_mesh(m, voxel_size=0.0)
    with pytest.raises(gestalt.InvalidInput):
        gestalt.LevelSet.from_mesh(m)
    with pytest.raises(gestalt.GeometryError, match="kMaxLevelSetVoxels"):
        gestalt.LevelSet.from_mesh(m, voxel_size=1e-5)
    with pytest.raises(gestalt.InvalidInput):
        a + gestalt.LevelSet.from_mesh(m, voxel_size=0.1)
    with pytest.raises(gestalt.InvalidInput):
        gestalt.Octree.from_mesh(m, [0, 0, 0], 1.0, -1)
    with pytest.raises(gestalt.GeometryError, match="maxNodes = 100"):
        gestalt.Octree.from_mesh(gestalt.sphere(0.9).mesh, [-1, -1, -1], 2.0, 6, max_nodes=100)
