#!/usr/bin/env python3
"""A terrain patch: the Bézier surface interpolating a grid of heights (lecture example 9.8).

    python3 examples/terrain_patch.py [--out DIR] [--size N] [--tolerance T]

Heights on an N x N grid (default 7: 36 bicubic patches) from a fixed sum of waves; the C1
Bézier surface passes through every grid point. Tessellated crack-free to the tolerance; writes
DIR/terrain_patch.stl and DIR/terrain_patch.svg (hidden-line) and prints one line, with the
largest miss of a grid point (zero up to rounding).
"""
import argparse
import math
import os

import numpy as np

import gestalt


def heights(n):
    """An (n, n, 3) grid: x, y in [0, n-1], z a fixed sum of waves."""
    x, y = np.meshgrid(np.arange(n, dtype=float), np.arange(n, dtype=float), indexing="ij")
    z = 0.6 * np.sin(0.9 * x) * np.cos(0.7 * y) + 0.3 * np.cos(0.5 * x + 1.3 * y) + 0.05 * x
    return np.stack([x, y, z], axis=-1)


def main(argv=None):
    parser = argparse.ArgumentParser(description="A Bezier surface through a grid of heights (STL + SVG).")
    parser.add_argument("--out", default="out", help="output directory (default out)")
    parser.add_argument("--size", type=int, default=7, help="grid points per side (default 7)")
    parser.add_argument("--tolerance", type=float, default=1e-3, help="chordal tolerance (default 1e-3)")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    grid = heights(args.size)
    patches = gestalt.interpolate_grid(grid)
    n = args.size - 1
    miss = max(float(np.max(np.abs(patches[a * n + b].evaluate(0, 0) - grid[a, b]))) for a in range(n) for b in range(n))
    result = gestalt.tessellate_patches(patches, gestalt.Tolerance.chordal_only(args.tolerance))
    gestalt.write_mesh(result.mesh, os.path.join(args.out, "terrain_patch.stl"))
    gestalt.render(result.mesh, os.path.join(args.out, "terrain_patch.svg"), view="iso", style="hidden-line")
    print(f"terrain: grid {args.size}x{args.size}, patches {len(patches)}, triangles {result.mesh.triangle_count}, "
          f"bound {result.chordal_error:.3e}, largest miss of a grid point {miss:.1e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
