#!/usr/bin/env python3
"""The Utah teapot: 32 bicubic Bézier patches, tessellated crack-free to one tolerance.

    python3 examples/teapot.py [teapot.bpt] [--out DIR] [--tolerance T]

Reads the .bpt file (default /work/shared/data/teapot.bpt), tessellates all patches at 1e-3
with shared edges sampled alike on both sides, and writes DIR/teapot.stl and DIR/teapot.png
(shaded). Prints one line: patches, shared edges, triangles, the proven bound, time.
"""
import argparse
import os
import sys
import time

import gestalt

DEFAULT_PATH = "/work/shared/data/teapot.bpt"


def main(argv=None):
    parser = argparse.ArgumentParser(description="The Utah teapot tessellated crack-free (STL + shaded PNG).")
    parser.add_argument("path", nargs="?", default=DEFAULT_PATH, help=f"the .bpt file (default {DEFAULT_PATH})")
    parser.add_argument("--out", default="out", help="output directory (default out)")
    parser.add_argument("--tolerance", type=float, default=1e-3, help="chordal tolerance (default 1e-3)")
    args = parser.parse_args(argv)
    if not os.path.exists(args.path):
        print(f"teapot.py: no teapot file at {args.path}; pass the path of teapot.bpt as the first argument",
              file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    patches = gestalt.read_bpt(args.path)
    t0 = time.perf_counter()
    result = gestalt.tessellate_patches(patches, gestalt.Tolerance.chordal_only(args.tolerance))
    seconds = time.perf_counter() - t0
    gestalt.write_mesh(result.mesh, os.path.join(args.out, "teapot.stl"))
    gestalt.render(result.mesh, os.path.join(args.out, "teapot.png"), style="shaded")
    print(f"teapot: patches {len(patches)}, shared edges {result.shared_edges}, triangles {result.mesh.triangle_count}, "
          f"bound {result.chordal_error:.3e}, time {seconds:.3f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
