"""One way to compose (python/bind_compose.cpp): + - & across every solid result, Solid(x) of
each, OpenSCAD's translate / rotate / scale / mirror, d= beside r=, a number as a tolerance."""
import math

import numpy as np
import pytest

import gestalt


def test_sphere_minus_cylinder_just_works():
    # Given two Tessellated primitives, when one is subtracted from the other, then a Solid results
    # whose volume is the analytic one within what the chordal bounds allow.
    sphere = gestalt.sphere(1.0, 1e-3)
    rod = gestalt.cylinder(0.3, 3.0, 1e-3, center=True)
    part = sphere - rod
    assert isinstance(part, gestalt.Solid)
    # Exact: the sphere less the drilled core, 4/3 pi (1 - 0.3^2)^(3/2) remains (napkin ring).
    exact = 4.0 / 3.0 * math.pi * (1 - 0.3**2) ** 1.5
    slack = 4 * math.pi * 1.0 * 1e-3 + 2 * math.pi * 0.3 * 2.0 * 1e-3  # area times chordal error, both surfaces
    assert exact - slack <= part.volume <= exact + slack


def test_every_pair_of_kinds_composes():
    # Given a Mesh, a Tessellated, a Solid, a PatchMesh and a CsgTree, every pair composes.
    cube = gestalt.box(2.0, center=True)
    ball = gestalt.sphere(1.2, 1e-2)
    solid = gestalt.Solid(gestalt.box(1.0))
    patches = gestalt.revolve(gestalt.Nurbs2.from_bspline(gestalt.interpolate_cubic_spline(
        np.array([(0.0, -0.5), (0.4, 0.0), (0.0, 0.5)])).to_bspline()), tolerance=1e-2)
    tree = gestalt.CsgTree.leaf(solid)
    kinds = [cube, ball, solid, patches]
    for a in kinds:
        for b in kinds:
            for result in (a + b, a - b, a & b):
                assert isinstance(result, gestalt.Solid)
    assert isinstance(tree + cube, gestalt.CsgTree) and isinstance(tree - ball, gestalt.CsgTree)
    assert (tree & cube).evaluate().volume == pytest.approx(1.0, abs=1e-12)
    assert (cube + tree).volume == pytest.approx(8.0 + 0.0, abs=1e-12)  # the unit cube lies inside
    assert gestalt.Solid(ball).triangle_count == ball.mesh.triangle_count
    assert gestalt.Solid(tree).volume == pytest.approx(1.0, abs=1e-12)


def test_overlapping_meshes_unite_exactly():
    # Given two unit cubes overlapping by half, then union / difference / intersection are exact.
    a = gestalt.box(1.0)
    b = gestalt.box(1.0).translate((0.5, 0.0, 0.0))
    assert (a + b).volume == pytest.approx(1.5, abs=1e-15)
    assert (a - b).volume == pytest.approx(0.5, abs=1e-15)
    assert (a & b).volume == pytest.approx(0.5, abs=1e-15)


def test_open_mesh_operand_says_why_and_unknown_operand_is_a_type_error():
    m = gestalt.box(1.0)
    open_mesh = gestalt.Mesh(m.positions, m.triangles[:-1])
    with pytest.raises(gestalt.GeometryError, match="open"):
        gestalt.sphere(1.0) - open_mesh
    with pytest.raises(TypeError):
        gestalt.box(1.0) + 3


def bounds(x):
    b = x.bounds() if callable(x.bounds) else x.bounds
    return np.array(b.min), np.array(b.max)


def test_translate_rotate_scale_mirror_as_openscad():
    box = gestalt.box((1.0, 2.0, 3.0))
    lo, hi = bounds(box.translate((1, 2, 3)))
    assert lo.tolist() == [1, 2, 3] and hi.tolist() == [2, 4, 6]
    # rotate([90, 0, 0]) is about x: y -> z, z -> -y
    lo, hi = bounds(box.rotate([90, 0, 0]))
    np.testing.assert_allclose(lo, [0, -3, 0], atol=1e-12)
    np.testing.assert_allclose(hi, [1, 0, 2], atol=1e-12)
    # rotate([90, 90, 0]): about x first, then y: (x, y, z) -> (z, y, -x) after the first turn
    lo, hi = bounds(box.rotate([90, 90, 0]))
    np.testing.assert_allclose(lo, [0, -3, -1], atol=1e-12)
    np.testing.assert_allclose(hi, [2, 0, 0], atol=1e-12)
    # rotate(a) turns about z; rotate(a, v) about v
    for turned in (box.rotate(90), box.rotate(90, (0, 0, 1)), box.rotate([0, 0, 90])):
        lo, hi = bounds(turned)
        np.testing.assert_allclose(lo, [-2, 0, 0], atol=1e-12)
        np.testing.assert_allclose(hi, [0, 1, 3], atol=1e-12)
    assert gestalt.signed_volume(box.scale(2)) == pytest.approx(48.0, abs=1e-12)
    assert gestalt.signed_volume(box.scale((1, 2, 0.5))) == pytest.approx(6.0, abs=1e-12)
    mirrored = box.mirror((1, 0, 0))
    lo, hi = bounds(mirrored)
    assert lo.tolist() == [-1, 0, 0] and hi.tolist() == [0, 2, 3]
    assert gestalt.signed_volume(mirrored) == pytest.approx(6.0, abs=1e-12)  # still outward
    solid = gestalt.Solid(box)
    for moved in (solid.translate((1, 0, 0)), solid.rotate(30, (1, 1, 0)), solid.mirror((0, 0, 1))):
        assert isinstance(moved, gestalt.Solid) and moved.volume == pytest.approx(6.0, abs=1e-12)
    assert solid.scale(2).volume == pytest.approx(48.0, abs=1e-12)
    tree = gestalt.CsgTree.leaf(solid).translate((5, 0, 0))
    assert isinstance(tree, gestalt.CsgTree) and bounds(tree.evaluate())[0].tolist() == [5, 0, 0]


def max_neighbour_normal_angle(mesh):
    """The largest angle between the normals of triangles sharing an edge (numpy, independent)."""
    p, t = np.array(mesh.positions), np.array(mesh.triangles)
    n = np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]])
    n /= np.linalg.norm(n, axis=1)[:, None]
    faces = {}
    for f, tri in enumerate(t):
        for a, b in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
            faces.setdefault((min(a, b), max(a, b)), []).append(f)
    worst = 0.0
    for f, g in faces.values():
        worst = max(worst, math.atan2(np.linalg.norm(np.cross(n[f], n[g])), np.dot(n[f], n[g])))
    return worst


def test_tessellated_transforms_carry_the_bounds():
    sphere = gestalt.sphere(1.0, gestalt.Tolerance(chordal=1e-2, angle=0.3))
    moved = sphere.translate((1, 2, 3)).rotate(40, (1, 0, 1)).mirror((0, 1, 0))
    assert isinstance(moved, gestalt.Tessellated)
    assert moved.chordal_error == pytest.approx(sphere.chordal_error, rel=1e-15)
    assert moved.angle_error == sphere.angle_error
    doubled = sphere.scale(2)
    assert doubled.chordal_error == pytest.approx(2 * sphere.chordal_error, rel=1e-15)
    assert doubled.angle_error == sphere.angle_error
    # A non-uniform scale: the chordal bound grows by the largest factor, the angle is measured again.
    stretched = sphere.scale((1, 1, 3))
    assert stretched.chordal_error == pytest.approx(3 * sphere.chordal_error, rel=1e-15)
    assert stretched.angle_error == pytest.approx(max_neighbour_normal_angle(stretched.mesh), abs=1e-12)
    assert stretched.angle_error > sphere.angle_error


def test_shape2d_transforms():
    rect = gestalt.square((2.0, 1.0))
    assert rect.rotate(90).area == pytest.approx(2.0, abs=1e-9)
    xs = [x for c in rect.rotate(90).contours for x, _ in c]
    assert min(xs) == pytest.approx(-1.0, abs=1e-4) and max(xs) == pytest.approx(0.0, abs=1e-4)
    assert rect.scale((2.0, 3.0)).area == pytest.approx(12.0, abs=1e-9)
    assert rect.scale(0.5).area == pytest.approx(0.5, abs=1e-9)
    ys = [y for c in rect.translate((0.0, 5.0)).contours for _, y in c]
    assert min(ys) == pytest.approx(5.0) and max(ys) == pytest.approx(6.0)
    xs = [x for c in rect.mirror((1.0, 0.0)).contours for x, _ in c]
    assert min(xs) == pytest.approx(-2.0) and max(xs) == pytest.approx(0.0)
    assert rect.mirror((1.0, 0.0)).area == pytest.approx(2.0, abs=1e-9)


def test_diameter_beside_radius():
    assert gestalt.sphere(d=2.0, tolerance=1e-3).mesh == gestalt.sphere(1.0, 1e-3).mesh
    assert gestalt.cylinder(d=1.0, h=2.0).mesh == gestalt.cylinder(0.5, 2.0).mesh
    assert gestalt.cylinder(h=2.0, r1=1.0, r2=0.5).mesh == gestalt.cone(1.0, 0.5, 2.0).mesh
    assert gestalt.cone(d1=2.0, d2=0.0, h=1.0).mesh == gestalt.cone(1.0, 0.0, 1.0).mesh
    assert gestalt.openscad_cylinder(2.0, d=2.0, fn=8) == gestalt.openscad_cylinder(2.0, 1.0, fn=8)
    # OpenSCAD's defaults: r = 1, r1 and r2 default to r
    assert gestalt.openscad_cylinder(h=2.0, r1=3.0, fn=8) == gestalt.openscad_cylinder(2.0, 3.0, 1.0, fn=8)
    assert gestalt.openscad_sphere(d=4.0, fn=12) == gestalt.openscad_sphere(2.0, fn=12)
    assert gestalt.circle(d=2.0).area == gestalt.circle(1.0).area
    with pytest.raises(gestalt.InvalidInput, match="not both"):
        gestalt.sphere(1.0, d=2.0)
    with pytest.raises(gestalt.InvalidInput, match="radius or the diameter"):
        gestalt.sphere()


def test_a_number_is_a_chordal_tolerance():
    assert gestalt.sphere(1.0, 1e-3).mesh == gestalt.sphere(1.0, gestalt.Tolerance.chordal_only(1e-3)).mesh
    assert gestalt.torus(2.0, 0.5, 1e-2).mesh == gestalt.torus(2.0, 0.5, gestalt.Tolerance.chordal_only(1e-2)).mesh
    with pytest.raises(gestalt.InvalidInput, match="chordal"):
        gestalt.sphere(1.0, -1.0)
    with pytest.raises(TypeError):
        gestalt.sphere(1.0, True)
