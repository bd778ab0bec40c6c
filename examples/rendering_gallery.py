#!/usr/bin/env python3
"""The pictures of docs/RENDERING.md: every rendering option of gestalt.render, one picture each.

    python3 examples/rendering_gallery.py [--out DIR] [--size WxH]

Writes DIR/*.svg and DIR/*.png (default DIR out/rendering) and prints one line per picture.
docs/RENDERING.md shows the pictures this writes with --out docs/rendering; CI runs it into
build/out/python/rendering.
"""
import argparse
import os
import tempfile
from typing import Any

import gestalt

# Sphere minus three cylinders as OpenSCAD 2021.01 exports it (openscad -o part.csg).
PART_CSG = """difference() {
\tsphere($fn = 64, $fa = 12, $fs = 2, r = 10);
\tcylinder($fn = 64, $fa = 12, $fs = 2, h = 30, r1 = 4, r2 = 4, center = true);
\tmultmatrix([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]]) {
\t\tcylinder($fn = 64, $fa = 12, $fs = 2, h = 30, r1 = 4, r2 = 4, center = true);
\t}
\tmultmatrix([[0, 0, 1, 0], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]]) {
\t\tcylinder($fn = 64, $fa = 12, $fs = 2, h = 30, r1 = 4, r2 = 4, center = true);
\t}
}
"""


def part():
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "part.csg")
        with open(path, "w") as f:
            f.write(PART_CSG)
        return gestalt.read_csg(path).to_mesh()


def moved(mesh, v):
    return mesh.transformed(gestalt.Transform.translate(v))


def main(argv=None):
    parser = argparse.ArgumentParser(description="One picture per rendering option (docs/RENDERING.md).")
    parser.add_argument("--out", default="out/rendering", help="output directory (default out/rendering)")
    parser.add_argument("--size", default="360x270", help="picture size WxH (default 360x270)")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    w, h = (int(v) for v in args.size.split("x"))
    size = (w, h)

    the_part = part()
    floor = moved(gestalt.box((36, 36, 0.5), center=True), (0, 0, -10.75))
    sphere = gestalt.openscad_sphere(1.0, fn=18)
    cube = moved(gestalt.box((1.4, 1.4, 1.4), center=True), (2.2, 0, 0))
    terrain = gestalt.FractalTerrain(cell_size=50.0, amplitude=12.0, roughness=0.8, seed=3)
    ground = terrain.tessellate((0.0, 0.0), (100.0, 100.0), gestalt.Tolerance.chordal_only(10.0)).mesh
    row = [moved(gestalt.openscad_sphere(1.0, fn=32), (2.5 * i, 4.0 * i, 0)) for i in range(6)]
    cubes = [moved(gestalt.box((1, 1, 1), center=True), (1.6 * i, 0, 0)) for i in range(6)]

    pictures: list[tuple[str, Any, dict[str, Any]]] = [
        ("hidden_line.svg", the_part, dict(style="hidden-line")),
        ("hidden_dashed.svg", the_part, dict(style="hidden-dashed", line_width=1.2, line_color="#203060")),
        ("painter.svg", [sphere, cube], dict(style="painter", colors=["hsv(30,0.5,1)", "hsv(210,0.4,0.9)"])),
        ("silhouette.svg", ground, dict(style="silhouette", view="0.3,-1,0.7")),
        ("shading_flat.png", [sphere, cube], dict(style="shaded", shading="flat")),
        ("shading_gouraud.png", [sphere, cube], dict(style="shaded", shading="gouraud")),
        ("shading_phong.png", [sphere, cube], dict(style="shaded", shading="phong", material="0.15,0.7,0.6,40")),
        ("light_point.png", [the_part, floor], dict(style="shaded", lights=["point:6,-14,16@#fff0d0"], ambient=0.4)),
        ("light_spot.png", [the_part, floor],
         dict(style="shaded", lights=["spot:0,-6,30:0,0.2,-1:28:6@hls(40,0.8,1)"], ambient=0.4)),
        ("light_coloured.png", [the_part, floor],
         dict(style="shaded", lights=["directional:-1,-0.3,0.8@hsv(0,0.6,0.8)", "directional:1,-0.3,0.8@hsv(220,0.6,0.8)"],
              ambient=0.3)),
        ("shadows_hard.png", [the_part, floor],
         dict(style="shaded", lights=["directional:0.5,-0.3,1"], shadows="hard", ambient=0.35)),
        ("shadows_soft.png", [the_part, floor],
         dict(style="shaded", lights=["point:10,-8,24"], shadows="soft", ambient=0.35)),
        ("depth_cue.png", row, dict(style="shaded", depth_cue=True, view="1,-0.2,0.4")),
        ("colours_hsv.png", cubes, dict(style="shaded", colors=[f"hsv({60 * i},0.7,0.95)" for i in range(6)],
                                        view="0.2,-1,0.6")),
        ("perspective.png", cubes, dict(style="shaded", perspective=True, view="1.2,-1,0.5",
                                        colors=[f"hls({60 * i},0.55,0.6)" for i in range(6)])),
        ("transparency.png", [the_part, floor, moved(gestalt.openscad_sphere(4.0, fn=32), (-9, 10, -6.5))],
         dict(style="shaded", transparency=[0.6, 0, 0], colors=["hsv(200,0.5,0.9)", "#d8d8d8", "hsv(10,0.8,0.9)"],
              view="1,-1.4,0.8")),
        ("painter_transparency.svg", [sphere, cube], dict(style="painter", transparency=[0, 0.5])),
        ("texture_checker.png", [the_part, floor], dict(style="shaded", texture="checker:2.5", ambient=0.5)),
        ("bump_ripple.png", [the_part, floor],
         dict(style="shaded", bump="ripple:0.25:3", lights=["directional:0.4,-0.6,1"], ambient=0.4,
              material="0.15,0.7,0.5,30")),
        ("raycast_depth.png", [the_part, floor], dict(style="raycast-depth")),
        ("raycast_normal.png", [the_part, floor], dict(style="raycast-normal")),
        ("raycast_id.png", [the_part, floor, moved(sphere, (0, -14, -8))], dict(style="raycast-id")),
    ]
    for name, meshes, options in pictures:
        path = os.path.join(args.out, name)
        gestalt.render(meshes, path, size=size, **options)
        print(f"{name:22s} {os.path.getsize(path):8d} bytes  " + ", ".join(f"{k}={v!r}" for k, v in options.items()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
