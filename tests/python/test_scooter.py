"""The lecture's scooter (4.3) as a hierarchical scene (examples/scooter.py): every part's world
transform is the lecture's matrix product, computed here by hand with numpy."""
import importlib.util
import math

import numpy as np
import pytest


@pytest.fixture(scope="module")
def scooter(source_dir):
    spec = importlib.util.spec_from_file_location("gestalt_example_scooter", source_dir / "examples" / "scooter.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def rot(deg, axis):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    i, j = {"x": (1, 2), "y": (2, 0), "z": (0, 1)}[axis]
    m = np.eye(4)
    m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
    return m


def tr(x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def sc(x, y, z):
    return np.diag([x, y, z, 1.0])


def test_parts_are_placed_by_the_lectures_products(scooter):
    minutes = 37.0
    scene, depth = scooter.scooter(minutes)
    assert depth == 0
    # 16 + 32 spoke/tyre units of two cubes, five cubes of the steering group, five of the frame
    assert scene.geometry_count == 2 * 16 + 2 * 32 + 5 + 5
    parts = dict(scene.instances())
    up = rot(90, "x")  # the lecture's y up -> z up
    # Rear wheel, unit k (turned k + 1 times by 360/32): M_tr_hr M_rot_hr M_sc M_rot_rad^(k+1) M_tr_sr M_sc_sr
    k = 4
    spoke = up @ tr(3.65, 0, 0) @ rot(-minutes, "z") @ sc(0.6, 0.6, 1.2) @ rot(360 / 32 * (k + 1), "z") \
        @ tr(0, 0.5, 0) @ sc(0.02, 1.0, 0.02)
    assert np.allclose(parts[f"rear-{k}-spoke"].matrix, spoke, rtol=0, atol=1e-12)
    # the tyre piece's centre is 0.6 from the hub at the wheel's angle
    centre = parts[f"rear-{k}-tyre"].point([0, 0, 0])
    theta = math.radians(-minutes + 360 / 32 * (k + 1))
    assert np.allclose(centre, [3.65 - 0.6 * math.sin(theta), 0.0, 0.6 * math.cos(theta)], rtol=0, atol=1e-12)
    # Front wheel inside the steering group, turned by -0.2 minutes about the vertical
    front = up @ rot(-0.2 * minutes, "y") @ rot(-minutes, "z") @ sc(0.6, 0.6, 1.8) @ rot(360 / 16, "z") \
        @ tr(0, 1.0, 0) @ sc(0.3, 0.15, 0.1)
    assert np.allclose(parts["front-0-tyre"].matrix, front, rtol=0, atol=1e-12)
    # The handlebar turns with the steering group: its length axis is R_y(-0.2 m) e_z, in z-up
    bar = parts["handlebar"].vector([0, 0, 1])
    expected = up[:3, :3] @ rot(-0.2 * minutes, "y")[:3, :3] @ np.array([0, 0, 1.2])
    assert np.allclose(bar, expected, rtol=0, atol=1e-12)
    # The deck does not move with time
    assert np.array_equal(dict(scooter.scooter(0.0)[0].instances())["deck"].matrix, parts["deck"].matrix)


def test_frames_are_drawn(scooter, tmp_path):
    assert scooter.main(["--out", str(tmp_path), "--frames", "2", "--size", "200x120"]) == 0
    for n in range(2):
        assert (tmp_path / f"scooter_{n:02d}.svg").read_text().count('class="object"') == 106
        assert (tmp_path / f"scooter_{n:02d}.png").stat().st_size > 0
