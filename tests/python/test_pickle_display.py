"""Pickling (python/bind_pickle.cpp), notebook pictures (bind_display.cpp), paths and reprs."""
import concurrent.futures
import pathlib
import pickle

import numpy as np
import pytest

import gestalt


def test_mesh_pickles_bit_for_bit():
    mesh = gestalt.sphere(1.0, 1e-2).mesh
    mesh.normals = np.array(mesh.positions) * 2.0
    back = pickle.loads(pickle.dumps(mesh))
    assert back == mesh and back.normals.shape == mesh.normals.shape
    assert pickle.loads(pickle.dumps(gestalt.Mesh())) == gestalt.Mesh()


def test_solid_shape2d_tolerance_transform_pickle():
    solid = gestalt.Solid(gestalt.box(2.0)) - gestalt.sphere(1.0, 1e-2)
    back = pickle.loads(pickle.dumps(solid))
    assert back.triangle_count == solid.triangle_count and back.volume == solid.volume
    assert back.to_mesh() == solid.to_mesh()
    assert pickle.loads(pickle.dumps(gestalt.Solid())).empty
    shape = gestalt.square((2.0, 1.0)) - gestalt.circle(0.3).translate((1.0, 0.5))
    assert pickle.loads(pickle.dumps(shape)).contours == shape.contours
    tol = gestalt.Tolerance(chordal=1e-4, angle=0.2)
    back_tol = pickle.loads(pickle.dumps(tol))
    assert (back_tol.chordal, back_tol.angle) == (1e-4, 0.2)
    t = gestalt.Transform.translate((1, 2, 3)) @ gestalt.Transform.rotate_degrees(30, (0, 1, 1))
    back_t = pickle.loads(pickle.dumps(t))
    np.testing.assert_array_equal(back_t.matrix, t.matrix)
    np.testing.assert_allclose(back_t.inverse().matrix, t.inverse().matrix, atol=1e-15)


def _volume(solid):
    return solid.volume


def test_solids_cross_process_boundaries():
    # Given solids sent to worker processes (pickled), then the workers measure the same volumes.
    solids = [gestalt.Solid(gestalt.box(float(k))) for k in (1, 2, 3)]
    with concurrent.futures.ProcessPoolExecutor(2) as pool:
        assert list(pool.map(_volume, solids)) == [1.0, 8.0, 27.0]


def test_bad_pickle_state_is_refused():
    with pytest.raises(gestalt.InvalidInput, match="unpickling Mesh"):
        gestalt.Mesh.__new__(gestalt.Mesh).__setstate__((7, b"", b"", b"", b""))
    with pytest.raises(gestalt.InvalidInput, match="truncated"):
        gestalt.Mesh.__new__(gestalt.Mesh).__setstate__((1, b"\0" * 7, b"", b"", b""))


def test_notebook_pictures(tmp_path):
    part = gestalt.Solid(gestalt.box(1.0)) - gestalt.sphere(0.6, 1e-2)
    for shown in (part, part.to_mesh(), gestalt.sphere(1.0, 1e-2), gestalt.CsgTree.leaf(part)):
        svg = shown._repr_svg_()
        assert svg.lstrip().startswith("<?xml") or svg.lstrip().startswith("<svg")
        assert "<path" in svg or "<polyline" in svg
        png = shown._repr_png_()
        assert png[:8] == b"\x89PNG\r\n\x1a\n"
        (tmp_path / "shown.png").write_bytes(png)
        pixels = gestalt.read_png(tmp_path / "shown.png")
        assert pixels.shape == (360, 480, 4)
        covered = np.any(pixels[:, :, :3] != 255, axis=2).mean()
        assert 0.1 < covered < 0.9  # the part fills the frame less its margin
        assert len(np.unique(pixels.reshape(-1, 4), axis=0)) >= 4  # background and three shades at least
    assert gestalt.Solid()._repr_svg_() is None and gestalt.Mesh()._repr_png_() is None


def test_paths_everywhere(tmp_path, source_dir):
    mesh = gestalt.box(1.0)
    gestalt.write_mesh(mesh, tmp_path / "box.stl")
    assert gestalt.read_mesh(tmp_path / "box.stl").triangle_count == 12
    gestalt.render(mesh, tmp_path / "box.svg")
    assert (tmp_path / "box.svg").read_text().lstrip().startswith("<")
    # any solid result draws, alone or in a list (one SVG group each)
    part = gestalt.Solid(mesh) - gestalt.sphere(0.5, 1e-2)
    gestalt.render(part, tmp_path / "part.svg")
    gestalt.render([part, gestalt.sphere(0.3, 1e-2).translate((2, 0, 0))], tmp_path / "two.svg")
    assert (tmp_path / "two.svg").read_text().count('class="object"') == 2
    scene = gestalt.Scene()
    scene.add(gestalt.mesh_shape(gestalt.box(1.0)))
    gestalt.render_scene(scene, tmp_path / "scene.svg")
    assert (tmp_path / "scene.svg").exists()
    (tmp_path / "cube.csg").write_text("cube(size = [1, 2, 3], center = false);\n")
    assert gestalt.read_csg(tmp_path / "cube.csg").volume == pytest.approx(6.0, abs=1e-12)


def test_reprs_name_their_fields():
    assert repr(gestalt.square((2.0, 1.0))) == "Shape2d(contours=1, area=2.0)"
    assert repr(gestalt.CsgTree.leaf(gestalt.Solid(gestalt.box(1.0)))) == "CsgTree(planned_operations=0)"


def test_every_class_has_a_repr():
    missing = sorted(name for name, cls in vars(gestalt).items()
                     if isinstance(cls, type) and not issubclass(cls, BaseException)
                     and not name.startswith("_") and cls.__repr__ is object.__repr__)
    assert not missing, f"classes without __repr__: {missing}"
