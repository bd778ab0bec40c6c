"""Primitives: closed outward meshes within the asked tolerance; OpenSCAD's segment rules."""
import math

import numpy as np
import pytest

import gestalt

TOL = gestalt.Tolerance(chordal=1e-3, angle=0.0)


def check_solid(t, exact_volume, genus=0):
    """Invariants every tessellated primitive meets."""
    m = t.mesh
    report = gestalt.validate(m)
    assert report.valid_solid, report.defects
    assert gestalt.topology(m).genus == genus
    assert 0.0 < t.chordal_error <= TOL.chordal
    # Vertices lie on the surface and the faces within chordal_error of it, so the volume is
    # within (area x chordal_error) of the exact one.
    assert abs(gestalt.signed_volume(m) - exact_volume) <= gestalt.area(m) * t.chordal_error * 1.0001


def test_box_is_exact():
    b = gestalt.box((1, 2, 3))
    assert b.triangle_count == 12 and b.vertex_count == 8
    assert gestalt.signed_volume(b) == pytest.approx(6.0, rel=1e-15)
    assert gestalt.area(b) == pytest.approx(22.0, rel=1e-15)
    assert sorted(set(b.face_ids.tolist())) == [0, 1, 2, 3, 4, 5]
    assert gestalt.validate(b).valid_solid
    c = gestalt.box(2.0, center=True)
    np.testing.assert_array_equal(c.bounds().min, (-1, -1, -1))
    np.testing.assert_array_equal(c.bounds().max, (1, 1, 1))


def test_sphere():
    check_solid(gestalt.sphere(1.0, TOL), 4.0 / 3.0 * math.pi)


def test_cylinder_and_its_faces():
    t = gestalt.cylinder(0.5, 2.0, TOL)
    check_solid(t, math.pi * 0.25 * 2.0)
    lo, hi = t.mesh.bounds().min, t.mesh.bounds().max
    assert np.all(lo[:2] >= -0.5) and np.all(lo[:2] <= -0.5 + t.chordal_error) and lo[2] == 0.0
    assert np.all(hi[:2] <= 0.5) and np.all(hi[:2] >= 0.5 - t.chordal_error) and hi[2] == 2.0
    assert set(t.mesh.face_ids.tolist()) == {0, 1, 2}
    centred = gestalt.cylinder(0.5, 2.0, TOL, center=True).mesh
    assert centred.bounds().min[2] == -1.0 and centred.bounds().max[2] == 1.0


def test_cone_and_frustum():
    check_solid(gestalt.cone(1.0, 0.0, 2.0, TOL), math.pi * 2.0 / 3.0)
    check_solid(gestalt.cone(1.0, 0.5, 1.0, TOL), math.pi / 3.0 * (1.0 + 0.5 + 0.25))


def test_torus_has_genus_one():
    check_solid(gestalt.torus(2.0, 0.5, TOL), 2.0 * math.pi**2 * 2.0 * 0.25, genus=1)


def test_finer_tolerance_gives_more_triangles_and_a_smaller_error():
    coarse = gestalt.sphere(1.0, gestalt.Tolerance(chordal=1e-2))
    fine = gestalt.sphere(1.0, gestalt.Tolerance(chordal=1e-4))
    assert fine.mesh.triangle_count > coarse.mesh.triangle_count
    assert fine.chordal_error < coarse.chordal_error <= 1e-2


def test_angle_tolerance_is_met():
    t = gestalt.cylinder(1.0, 1.0, gestalt.Tolerance(chordal=0.5, angle=math.radians(10)))
    assert t.angle_error <= math.radians(10) + 1e-12


@pytest.mark.parametrize(
    "make",
    [
        lambda: gestalt.sphere(-1.0, TOL),
        lambda: gestalt.sphere(float("nan"), TOL),
        lambda: gestalt.cylinder(1.0, 0.0, TOL),
        lambda: gestalt.cone(0.0, 0.0, 1.0, TOL),
        lambda: gestalt.torus(1.0, 2.0, TOL),
        lambda: gestalt.box((1, 0, 1)),
        lambda: gestalt.sphere(1.0, gestalt.Tolerance(chordal=0.0)),
        lambda: gestalt.sphere(1.0, gestalt.Tolerance(chordal=1e-300)),
    ],
)
def test_bad_parameters_raise_invalid_input(make):
    with pytest.raises(gestalt.InvalidInput):
        make()


def test_bad_radius_carries_the_cpp_message():
    with pytest.raises(gestalt.InvalidInput, match=r"^Sphere: radius must be positive and finite, got -1"):
        gestalt.sphere(-1.0)


def test_bad_tolerance_carries_the_cpp_message():
    with pytest.raises(gestalt.InvalidInput, match="tolerance.chordal must be a positive finite length"):
        gestalt.sphere(1.0, gestalt.Tolerance(chordal=-1.0))


def test_openscad_fragment_count():
    assert gestalt.openscad_fragment_count(1.0, fn=7) == 7
    assert gestalt.openscad_fragment_count(10.0) == 30  # min(360/12, 2 pi 10 / 2) = 30
    assert gestalt.openscad_fragment_count(1.0) == 5  # at least 5
    assert gestalt.openscad_fragment_count(1e-7) == 3  # below 2^-20
    assert gestalt.openscad_fragment_count(100.0, fa=1.0, fs=1.0) == 360
    with pytest.raises(gestalt.InvalidInput):
        gestalt.openscad_fragment_count(1.0, fa=0.0)
    with pytest.raises(TypeError):
        gestalt.openscad_fragment_count(1.0, 7)  # fn, fa, fs are keyword-only


def test_openscad_circle_sphere_cylinder():
    c = gestalt.openscad_circle(2.0, fn=6)
    assert c.shape == (6, 2)
    np.testing.assert_array_equal(c[0], (2.0, 0.0))
    np.testing.assert_allclose(np.hypot(c[:, 0], c[:, 1]), 2.0, rtol=1e-15)
    s = gestalt.openscad_sphere(1.0, fn=8)
    assert s.vertex_count == 4 * 8  # (fn + 1) // 2 rings of fn vertices, none at the poles
    assert gestalt.validate(s).closed
    cyl = gestalt.openscad_cylinder(2.0, 1.0, fn=8)
    assert cyl.vertex_count == 16 and gestalt.validate(cyl).valid_solid
    cone = gestalt.openscad_cylinder(2.0, 1.0, 0.0, center=True, fn=8)
    assert gestalt.validate(cone).closed and cone.bounds().min[2] == -1.0
