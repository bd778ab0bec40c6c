#!/usr/bin/env python3
"""A fractal terrain block for printing (lecture 8.3.1, midpoint displacement).

    python3 examples/terrain_block.py [--out DIR] [--size S] [--pixels P] [--seed N]

The terrain is generated on demand for the view: the tolerance is half a pixel of a P-pixel
wide picture of the S x S region, and only the lattice levels that tolerance needs are made (the
reported bound is proven: the mesh is within it of every finer level). The block is closed with
walls and a flat bottom; it is checked as a valid solid, written as DIR/terrain_block.stl and
drawn as DIR/terrain_block.svg (hidden-line) and DIR/terrain_block.png (shaded). Two halves
generated separately are checked to agree bitwise with the whole (regeneration on demand).
"""
import argparse
import os

import numpy as np

import gestalt


def main(argv=None):
    parser = argparse.ArgumentParser(description="A fractal terrain block (STL + SVG + PNG).")
    parser.add_argument("--out", default="out", help="output directory (default out)")
    parser.add_argument("--size", type=float, default=40.0, help="edge of the square region (default 40)")
    parser.add_argument("--pixels", type=int, default=100, help="picture width the tolerance is chosen for (default 100)")
    parser.add_argument("--seed", type=int, default=2026, help="terrain seed (default 2026)")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    terrain = gestalt.FractalTerrain(cell_size=args.size / 2, amplitude=args.size / 10, roughness=0.9, seed=args.seed)
    tolerance = gestalt.Tolerance.chordal_only(0.5 * args.size / args.pixels)
    lo, hi = (0.0, 0.0), (args.size, args.size)
    block = terrain.tessellate(lo, hi, tolerance, solid=True)
    report = gestalt.validate(block.mesh)
    # On demand: the two halves of the region, generated alone, are the whole's heights bitwise.
    n = block.cells_x + 1
    whole = terrain.heights(block.level, block.i0, block.j0, n, n)
    left = terrain.heights(block.level, block.i0, block.j0, n // 2 + 1, n)
    right = terrain.heights(block.level, block.i0 + n // 2, block.j0, n - n // 2, n)
    agree = np.array_equal(left, whole[:, : n // 2 + 1]) and np.array_equal(right, whole[:, n // 2 :])
    gestalt.write_mesh(block.mesh, os.path.join(args.out, "terrain_block.stl"))
    gestalt.render(block.mesh, os.path.join(args.out, "terrain_block.svg"), view="iso", style="hidden-line")
    gestalt.render(block.mesh, os.path.join(args.out, "terrain_block.png"), view="iso", style="shaded")
    print(f"terrain block: level {block.level}, triangles {block.mesh.triangle_count}, tolerance {tolerance.chordal:.3e}, "
          f"bound {block.chordal_error:.3e}, volume {gestalt.signed_volume(block.mesh):.3f}, "
          f"valid solid {'yes' if report.valid_solid else 'no'}, tiles agree {'yes' if agree else 'no'}")
    return 0 if report.valid_solid and agree else 1


if __name__ == "__main__":
    raise SystemExit(main())
