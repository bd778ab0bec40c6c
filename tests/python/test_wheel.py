"""The main job in Python (examples/wheel.py): the parts the formula gives, one valid solid, and the same files as C++."""
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import gestalt

HUB = gestalt.cylinder(0.15, 0.3, gestalt.Tolerance.chordal_only(1e-3), center=True).mesh


def rotation_z(degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def expected_boxes(n):
    """(centre, size, rotation) of each box of the wheel, from the formula (not the stack)."""
    tyre = 2 * 1.075 * math.tan(math.pi / n) + 0.02
    for k in range(1, n + 1):
        r = rotation_z(360.0 * k / n)
        yield r @ (0.0, 0.5, 0.0), (0.02, 1.0, 0.02), r
        yield r @ (0.0, 1.0, 0.0), (tyre, 0.15, 0.1), r


def expected_bbox(n):
    corners = [HUB.positions]
    signs = np.array([[sx, sy, sz] for sx in (-0.5, 0.5) for sy in (-0.5, 0.5) for sz in (-0.5, 0.5)])
    for centre, size, r in expected_boxes(n):
        corners.append(centre + (signs * size) @ r.T)
    pts = np.vstack(corners)
    return pts.min(axis=0), pts.max(axis=0)


@pytest.mark.parametrize("n", [16, 5, 32])
def test_wheel_parts_are_what_the_formula_gives(wheel_example, n):
    # Given n spokes, the parts are the hub and 2n boxes placed as the formula says.
    parts = wheel_example.wheel_parts(n)
    assert len(parts) == 1 + 2 * n
    whole = gestalt.Mesh(np.zeros((0, 3)), np.zeros((0, 3), dtype=np.uint32))
    for p in parts:
        whole.append(p)
    lo, hi = expected_bbox(n)
    np.testing.assert_allclose(whole.bounds().min, lo, atol=1e-14)
    np.testing.assert_allclose(whole.bounds().max, hi, atol=1e-14)
    for part, (centre, size, _) in zip(parts[1:], expected_boxes(n)):
        assert gestalt.signed_volume(part) == pytest.approx(np.prod(size), rel=1e-12)
        np.testing.assert_allclose(gestalt.centroid(part), centre, atol=1e-14)


@pytest.mark.parametrize("n", [16, 5])
def test_wheel_is_one_valid_solid_of_genus_n_plus_1(wheel_example, n):
    # When the parts are united and the axle hole subtracted, the wheel is one closed
    # 2-manifold with n openings between the spokes and one axle hole.
    wheel = wheel_example.build_wheel(n).to_mesh()
    report = gestalt.validate(wheel)
    assert report.valid_solid, report.defects
    info = gestalt.info(wheel)
    assert info["components"] == 1 and info["genus"] == n + 1
    # Overlaps are counted once: below the sum of the parts, above the largest part.
    volumes = [gestalt.signed_volume(p) for p in wheel_example.wheel_parts(n)]
    assert max(volumes) < info["volume"] < sum(volumes)
    # The axle hole removes the centre: no vertex closer to the axis than its radius 0.05 - tol.
    r = np.hypot(wheel.positions[:, 0], wheel.positions[:, 1])
    assert r.min() >= 0.05 - 1e-3 - 1e-12


def test_wheel_refuses_a_bad_spoke_count(wheel_example):
    with pytest.raises(gestalt.InvalidInput, match="--spokes must be between 3 and 10000"):
        wheel_example.build_wheel(2)


def test_main_writes_the_files_that_read_back(wheel_example, tmp_path, capsys):
    assert wheel_example.main(["--spokes", "8", "--out", str(tmp_path)]) == 0
    printed = capsys.readouterr().out
    assert "closed      yes" in printed and "genus       9" in printed
    wheel = wheel_example.build_wheel(8).to_mesh()
    for ext in ("stl", "obj", "ply"):
        back = gestalt.read_mesh(tmp_path / f"wheel.{ext}")
        if ext == "stl":  # float32: what the snap to its grid collapsed is gone, the file stays a solid
            assert back.triangle_count <= wheel.triangle_count
            assert gestalt.validate(back).valid_solid
        else:
            assert back.triangle_count == wheel.triangle_count
        rel = 1e-6 if ext == "stl" else 1e-15  # binary STL stores float32
        assert gestalt.signed_volume(back) == pytest.approx(gestalt.signed_volume(wheel), rel=rel)
    for ext in ("obj", "ply"):  # exact positions (in canonical order, see same_solid)
        same_solid(gestalt.read_mesh(tmp_path / f"wheel.{ext}"), wheel)
    assert (tmp_path / "wheel.svg").read_text().startswith("<?xml") or "<svg" in (tmp_path / "wheel.svg").read_text()
    assert (tmp_path / "wheel.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_script_runs_from_the_command_line(source_dir, tmp_path):
    out = subprocess.run([sys.executable, str(source_dir / "examples" / "wheel.py"), "--out", str(tmp_path)],
                         capture_output=True, text=True, check=True).stdout
    assert "wheel with 16 spokes" in out and (tmp_path / "wheel.stl").is_file()


def same_solid(a, b):
    """Same vertices bit for bit, same number of triangles, same volume and area.

    The CSG result's vertices are canonical (sorted), but the triangulation of a planar face with
    co-circular corners can differ between two evaluations in one process: CGAL's corefinement
    visits intersections in an order that depends on memory addresses (kernel/csg/README.md).
    """
    np.testing.assert_array_equal(a.positions, b.positions)
    assert a.triangle_count == b.triangle_count
    assert gestalt.signed_volume(a) == pytest.approx(gestalt.signed_volume(b), rel=1e-12)
    assert gestalt.area(a) == pytest.approx(gestalt.area(b), rel=1e-12)


def test_cpp_and_python_make_the_same_solid(wheel_example, tmp_path):
    exe = os.environ.get("GESTALT_WHEEL_EXE")
    if not exe:
        pytest.skip("GESTALT_WHEEL_EXE is not set (ctest sets it to the example_wheel binary)")
    if not pathlib.Path(exe).is_file():
        pytest.skip(f"{exe} is not built")
    for n in (16, 7):
        cpp, py = tmp_path / f"cpp{n}", tmp_path / f"py{n}"
        subprocess.run([exe, "--spokes", str(n), "--out", str(cpp)], check=True, capture_output=True)
        assert wheel_example.main(["--spokes", str(n), "--out", str(py)]) == 0
        for name in ("wheel.obj", "wheel.ply"):
            same_solid(gestalt.read_mesh(cpp / name), gestalt.read_mesh(py / name))
        same_solid(gestalt.read_mesh(cpp / "wheel.ply"), wheel_example.build_wheel(n).to_mesh())
