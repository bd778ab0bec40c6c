"""Scenes through the Python module: instancing, culling, tolerance by distance, files."""
import os

import pytest

import gestalt


def perspective_camera():
    cam = gestalt.Camera.look_at((0, -4, 0), (0, 0, 0), (0, 0, 1))
    return cam.perspective(0.8, 800 / 600, 0.05, 100.0).viewport(800, 600)


def test_far_instance_is_coarser_and_outside_is_culled():
    scene = gestalt.Scene()
    sphere = gestalt.sphere_shape(1.0)
    scene.add(sphere, gestalt.Transform(), "near")
    scene.add(sphere, gestalt.Transform.translate((0, 36, 0)), "far")
    scene.add(sphere, gestalt.Transform.translate((0, -10, 0)), "behind")
    assert scene.geometry_count == 3
    result = gestalt.tessellate_for_view(scene, perspective_camera())
    near, far, behind = result.nodes
    assert (near["name"], far["name"], behind["name"]) == ("near", "far", "behind")
    assert behind["culled"] and behind["triangles"] == 0
    assert near["triangles"] > 4 * far["triangles"] > 0
    assert far["tolerance"] > 6 * near["tolerance"]
    assert len(result.meshes) == 2 and result.names == ["near", "far"]
    assert result.tessellations == 2


def test_render_scene_writes_named_groups(tmp_path):
    scene = gestalt.Scene()
    group = scene.add_transform(gestalt.Scene.ROOT, gestalt.Transform.translate((1, 0, 0)), "group")
    scene.add_geometry(group, gestalt.cylinder_shape(0.5, 1.0, center=True), "post")
    scene.add(gestalt.mesh_shape(gestalt.box(1.0, center=True)), gestalt.Transform.translate((-1, 0, 0)), "block")
    svg = tmp_path / "scene.svg"
    gestalt.render_scene(scene, str(svg), view="iso", style="hidden-dashed", size=(300, 200))
    text = svg.read_text()
    assert '<g class="object" id="post"' in text and '<g class="object" id="block"' in text
    png = tmp_path / "scene.png"
    gestalt.render_scene(scene, str(png), style="shaded")
    assert os.path.getsize(png) > 1000
    with pytest.raises(gestalt.InvalidInput):
        gestalt.render_scene(scene, str(tmp_path / "x.svg"), style="shaded")


def test_bad_scene_input_raises():
    scene = gestalt.Scene()
    node = scene.add(gestalt.torus_shape(2.0, 0.5))
    with pytest.raises(gestalt.InvalidInput):
        scene.add_geometry(node, gestalt.sphere_shape(1.0))  # under a geometry node
    with pytest.raises(gestalt.InvalidInput):
        gestalt.sphere_shape(-1.0)
    with pytest.raises(gestalt.InvalidInput):
        gestalt.cone_shape(0.0, 0.0, 1.0)
    assert "torus" in repr(gestalt.torus_shape(2.0, 0.5))
