#!/usr/bin/env python3
"""A rounded part by offsetting a CSG result as a level set (kernel/volume).

    python3 examples/rounded_part.py [--out DIR] [--radius R] [--voxel H]

A plate with a boss, minus a bore (exact CSG on Solids), turned into a signed distance field
(OpenVDB level set, voxel size H) and rounded by offsets, which meshes cannot do simply:
eroding by R then dilating by R rounds the convex edges (an opening), dilating then eroding
rounds the concave ones (a closing). Writes DIR/rounded_part.stl and DIR/rounded_part.svg
(hidden-line drawing) and prints one line of figures: the volume against the sharp part's
exact one, the octree's bracket of the rounded part's volume, and whether the mesh is a
valid solid. Needs the module on the path (PYTHONPATH=<build>/python).
"""
import argparse
import math
import os

import gestalt


def translated(mesh, d):
    return mesh.transformed(gestalt.Transform.translate(d))


def sharp_part():
    """Plate 2 x 1.4 x 0.4 with a cylindrical boss r=0.5 h=0.5 on top, bored through (r=0.2)."""
    tol = gestalt.Tolerance(chordal=1e-3)
    plate = gestalt.Solid(translated(gestalt.box([2.0, 1.4, 0.4]), [-1.0, -0.7, 0.0]))
    boss = gestalt.Solid(translated(gestalt.cylinder(0.5, 0.5, tol).mesh, [0.0, 0.0, 0.4]))
    bore = gestalt.Solid(translated(gestalt.cylinder(0.2, 1.2, tol).mesh, [0.0, 0.0, -0.1]))
    return (plate + boss) - bore


def main(argv=None):
    parser = argparse.ArgumentParser(description="A rounded part by level-set offsets of a CSG result (STL + SVG).")
    parser.add_argument("--out", default="out", help="output directory (default out)")
    parser.add_argument("--radius", type=float, default=0.08, help="rounding radius (default 0.08; walls thinner than 2R vanish)")
    parser.add_argument("--voxel", type=float, default=0.04, help="voxel size (default 0.04)")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)

    part = sharp_part()
    exact = 2.0 * 1.4 * 0.4 + math.pi * 0.5 ** 2 * 0.5 - math.pi * 0.2 ** 2 * 0.9
    field = gestalt.LevelSet.from_solid(part, voxel_size=args.voxel)
    r = args.radius
    rounded = field.offset(-r).offset(r).offset(r).offset(-r)  # opening, then closing
    result = rounded.to_mesh()
    mesh = result.mesh
    report = gestalt.validate(mesh)
    lo, size = gestalt.Octree.cube_around(mesh.bounds())
    bracket = gestalt.Octree.from_mesh(mesh, lo, size, 6).volume_bounds if report.valid_solid else (math.nan, math.nan)

    gestalt.write_mesh(mesh, os.path.join(args.out, "rounded_part.stl"))
    gestalt.render(mesh, os.path.join(args.out, "rounded_part.svg"), view="iso", style="hidden-line")
    print(f"rounded part: triangles {mesh.triangle_count}, voxel {result.voxel_size:g}, radius {r:g}, "
          f"volume {gestalt.signed_volume(mesh):.4f} (sharp {exact:.4f}), octree bracket "
          f"[{bracket[0]:.4f}, {bracket[1]:.4f}], valid solid {'yes' if report.valid_solid else 'no'}")
    return 0 if report.valid_solid else 1


if __name__ == "__main__":
    raise SystemExit(main())
