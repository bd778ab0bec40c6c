"""The main job in Python (examples/wheel.py): what the formula gives, and the same files as C++."""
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
    tyre = 2 * 1.075 * math.tan(math.pi / n)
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
def test_wheel_is_what_the_formula_gives(wheel_example, n):
    # Given n spokes, when the wheel is built, then it is the hub plus 2n separate boxes.
    wheel = wheel_example.build_wheel(n)
    assert wheel.triangle_count == HUB.triangle_count + 2 * n * 12
    assert wheel.vertex_count == HUB.vertex_count + 2 * n * 8
    lo, hi = expected_bbox(n)
    np.testing.assert_allclose(wheel.bounds().min, lo, atol=1e-14)
    np.testing.assert_allclose(wheel.bounds().max, hi, atol=1e-14)
    # The shells are separate, so the signed volume is the sum of theirs.
    boxes = sum(np.prod(size) for _, size, _ in expected_boxes(n))
    assert gestalt.signed_volume(wheel) == pytest.approx(boxes + gestalt.signed_volume(HUB), rel=1e-12)
    info = gestalt.info(wheel)
    assert info["closed"] and info["manifold"]
    assert info["genus"] == 0 and info["components"] == 1 + 2 * n


def test_wheel_refuses_a_bad_spoke_count(wheel_example):
    with pytest.raises(gestalt.InvalidInput, match="--spokes must be between 3 and 10000"):
        wheel_example.build_wheel(2)


def test_main_writes_three_files_that_read_back(wheel_example, tmp_path, capsys):
    assert wheel_example.main(["--spokes", "8", "--out", str(tmp_path)]) == 0
    printed = capsys.readouterr().out
    assert "closed      yes" in printed and f"triangles   {HUB.triangle_count + 8 * 24}" in printed
    wheel = wheel_example.build_wheel(8)
    for ext in ("stl", "obj", "ply"):
        back = gestalt.read_mesh(tmp_path / f"wheel.{ext}")
        assert back.triangle_count == wheel.triangle_count
        rel = 1e-6 if ext == "stl" else 1e-15  # binary STL stores float32
        assert gestalt.signed_volume(back) == pytest.approx(gestalt.signed_volume(wheel), rel=rel)
    for ext in ("obj", "ply"):  # exact
        back = gestalt.read_mesh(tmp_path / f"wheel.{ext}")
        np.testing.assert_array_equal(back.positions, wheel.positions)
        np.testing.assert_array_equal(back.triangles, wheel.triangles)


def test_script_runs_from_the_command_line(source_dir, tmp_path):
    out = subprocess.run([sys.executable, str(source_dir / "examples" / "wheel.py"), "--out", str(tmp_path)],
                         capture_output=True, text=True, check=True).stdout
    assert "wheel with 16 spokes" in out and (tmp_path / "wheel.stl").is_file()


def test_cpp_and_python_write_identical_files(wheel_example, tmp_path):
    exe = os.environ.get("GESTALT_WHEEL_EXE")
    if not exe:
        pytest.skip("GESTALT_WHEEL_EXE is not set (ctest sets it to the example_wheel binary)")
    if not pathlib.Path(exe).is_file():
        pytest.skip(f"{exe} is not built")
    for n in (16, 7):
        cpp, py = tmp_path / f"cpp{n}", tmp_path / f"py{n}"
        subprocess.run([exe, "--spokes", str(n), "--out", str(cpp)], check=True, capture_output=True)
        assert wheel_example.main(["--spokes", str(n), "--out", str(py)]) == 0
        for name in ("wheel.stl", "wheel.obj", "wheel.ply"):
            assert (cpp / name).read_bytes() == (py / name).read_bytes(), name
        back, wheel = gestalt.read_mesh(cpp / "wheel.ply"), wheel_example.build_wheel(n)
        np.testing.assert_array_equal(back.positions, wheel.positions)
        np.testing.assert_array_equal(back.triangles, wheel.triangles)
