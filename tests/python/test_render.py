"""Camera: the viewing pipeline through the Python module."""
import numpy as np
import pytest

import gestalt


def test_orthographic_camera_maps_the_target_to_the_image_centre():
    cam = gestalt.Camera.look_at((0, 0, 5), (0, 0, 0), (0, 1, 0))
    same = cam.orthographic(1.0, 1.0, 0.1, 10.0).viewport(200, 100)
    assert same is cam  # setters chain on the same camera
    assert (cam.width, cam.height, cam.is_perspective) == (200, 100, False)
    px = cam.to_pixel((0, 0, 0))
    np.testing.assert_allclose(px[:2], (100, 50), atol=1e-9)
    assert -1.0 <= px[2] <= 1.0
    above = cam.to_pixel((0, 0.5, 0))
    assert above[1] < px[1]  # y grows downwards
    np.testing.assert_allclose(cam.camera_from_world.point((0, 0, 0)), (0, 0, -5), atol=1e-12)


def test_perspective_camera_and_bad_up_vector():
    cam = gestalt.Camera.look_at((0, 0, 5), (0, 0, 0), (0, 1, 0)).perspective(0.8, 1.0, 0.1, 100.0)
    assert cam.is_perspective
    near, far = cam.to_pixel((0, 0, 4)), cam.to_pixel((0, 0, -50))
    assert near[2] < far[2]
    with pytest.raises(gestalt.InvalidInput):
        gestalt.Camera.look_at((0, 0, 5), (0, 0, 0), (0, 0, 1))


def test_read_png_gives_what_render_wrote(tmp_path):
    # A unit cube drawn by painter at 64 x 48 from the front: white corners, grey middle.
    cube = gestalt.box((1, 1, 1), center=True)
    path = tmp_path / "cube.png"
    gestalt.render(cube, str(path), view="front", style="painter", size=(64, 48))
    img = gestalt.read_png(path)
    assert img.shape == (48, 64, 4) and img.dtype == np.uint8
    assert tuple(img[0, 0]) == (255, 255, 255, 255)
    assert img[24, 32, :3].max() < 255 and img[24, 32, 3] == 255
    with pytest.raises(FileNotFoundError, match="nothing.png"):
        gestalt.read_png(tmp_path / "nothing.png")


def test_render_silhouette_of_a_tilted_plane_shows_every_curve_whole(tmp_path):
    # Given the plane z = 0.2 x sampled on a 9 x 7 grid, seen from the front and above, when
    # drawn with style="silhouette", then nothing hides anything: 7 curves y = const, each one
    # polyline from x = 0 to x = 8, and no hidden line.
    xs, ys = np.meshgrid(np.arange(9.0), np.arange(7.0))
    positions = np.stack([xs.ravel(), ys.ravel(), 0.2 * xs.ravel()], axis=1)
    tris = []
    for j in range(6):
        for i in range(8):
            v = 9 * j + i
            tris += [(v, v + 1, v + 10), (v, v + 10, v + 9)]
    mesh = gestalt.Mesh(positions, np.array(tris))
    path = tmp_path / "plane.svg"
    gestalt.render(mesh, str(path), view="0,-1,1", style="silhouette", size=(400, 300))
    text = path.read_text()
    assert 'class="hidden' not in text
    paths = [line for line in text.splitlines() if 'class="visible curve"' in line]
    assert sum(p.count("M") for p in paths) == 7
    with pytest.raises(gestalt.InvalidInput, match="one height field"):
        gestalt.render([mesh, mesh], str(path), style="silhouette")


def test_render_shaded_takes_colours_lights_and_shadows(tmp_path):
    # Given a unit cube seen from the front lit from the eye, when shaded with colors=["#0000ff"],
    # ambient 0 and material kd 1, then its face's centre pixel is pure blue at full value.
    cube = gestalt.box((1, 1, 1), center=True)
    path = tmp_path / "blue.png"
    gestalt.render(cube, str(path), view="front", style="shaded", size=(64, 48), colors=["#0000ff"],
                   lights=["directional:0,-1,0"], ambient=0.0, material="0,1,0,1", shading="flat",
                   shadows="soft", depth_cue=False)
    img = gestalt.read_png(path)
    assert tuple(img[24, 32]) == (0, 0, 255, 255)
    with pytest.raises(gestalt.InvalidInput, match="light 'lamp'"):
        gestalt.render(cube, str(path), style="shaded", lights=["lamp"])
