"""Solids with operators, the CSG tree, 2D shapes, extrusions and the .csg reader."""
import math
import os
import shutil

import pytest

import gestalt


def cube_solid(size=1.0, center=False):
    return gestalt.Solid(gestalt.box(size, center=center))


def test_solid_operators_as_build123d():
    # Given two unit-overlapping 2-cubes, then union, difference and intersection volumes are exact.
    a = cube_solid(2.0)
    b = cube_solid(2.0).transformed(gestalt.Transform.translate([1, 0, 0]))
    assert (a + b).volume == pytest.approx(12.0, abs=1e-12)
    assert (a - b).volume == pytest.approx(4.0, abs=1e-12)
    assert (a & b).volume == pytest.approx(4.0, abs=1e-12)
    assert (a - a).empty
    mesh = (a + b).to_mesh()
    assert gestalt.validate(mesh).valid_solid


def test_open_mesh_is_refused():
    m = gestalt.box(1.0)
    open_mesh = gestalt.Mesh(m.positions, m.triangles[:-1])
    with pytest.raises(gestalt.GeometryError):
        gestalt.Solid(open_mesh)


def test_csg_tree_and_hull():
    a = gestalt.CsgTree.leaf(cube_solid(1.0))
    b = gestalt.CsgTree.leaf(cube_solid(1.0), gestalt.Transform.translate([3, 0, 0]))
    assert (a + b).evaluate().volume == pytest.approx(2.0)
    h = gestalt.hull([cube_solid(1.0), cube_solid(1.0).transformed(gestalt.Transform.translate([3, 0, 0]))])
    assert h.volume == pytest.approx(4.0)


def test_shapes_and_extrusions():
    sq = gestalt.square([4, 4], center=True)
    ring = sq - gestalt.square([2, 2], center=True)
    assert ring.area == pytest.approx(12.0)
    assert gestalt.linear_extrude(ring, height=2).volume == pytest.approx(24.0)
    c = gestalt.circle(1.0, fn=16)
    assert c.area == pytest.approx(8 * math.sin(2 * math.pi / 16))
    grown = gestalt.square([2, 2]).offset(delta=1)
    assert grown.area == pytest.approx(16.0, abs=1e-6)
    torus = gestalt.rotate_extrude(gestalt.square([1, 1]).translated(1, 0), fn=12)
    assert torus.volume == pytest.approx(6 * math.sin(2 * math.pi / 12) * 3)
    with pytest.raises(gestalt.InvalidInput, match="crosses the axis"):
        gestalt.rotate_extrude(sq)
    tri = gestalt.polygon([[0, 0], [2, 0], [0, 2]])
    assert tri.area == pytest.approx(2.0)


def test_read_csg(tmp_path):
    p = tmp_path / "part.csg"
    p.write_text("difference() {\n  cube(size = [2, 2, 2], center = true);\n"
                 "  sphere($fn = 0, $fa = 12, $fs = 2, r = 1.2);\n}\n")
    s = gestalt.read_csg(str(p))
    ours = gestalt.read_csg(str(p), tolerance=1e-3)
    assert 0 < s.volume < 8 and 0 < ours.volume < 8
    assert gestalt.validate(s.to_mesh()).valid_solid
    bad = tmp_path / "bad.csg"
    bad.write_text("cube(size = 1);\n  sphere(r = foo);\n")
    with pytest.raises(gestalt.ParseError) as e:
        gestalt.read_csg(str(bad))
    assert e.value.line == 2 and e.value.column == 14


@pytest.mark.skipif(shutil.which("openscad") is None, reason="openscad is not installed")
def test_read_scad(tmp_path, monkeypatch):
    # Given a .scad with a parameter: -D through `defines`, cached .csg in XDG_CACHE_HOME
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    p = tmp_path / "p.scad"
    p.write_text("n = 1;\ncube(n);\n")
    assert gestalt.read_scad(str(p)).volume == pytest.approx(1.0, abs=1e-12)
    assert gestalt.read_scad(str(p), defines={"n": "2"}).volume == pytest.approx(8.0, abs=1e-12)
