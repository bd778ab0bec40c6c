#!/usr/bin/env python3
"""A vase by revolution of a spline profile (lecture 9.3).

    python3 examples/vase.py [--out DIR] [--tolerance T]

The profile is the C2 cubic spline through a few (r, z) points, starting on the axis at the
bottom; it is turned once about z as exact rational patches, the open rim closed by a disk: a
valid closed solid. Writes DIR/vase.stl and DIR/vase.svg (hidden-line drawing) and prints one
line of figures. Needs numpy and the module on the path (PYTHONPATH=<build>/python).
"""
import argparse
import os

import numpy as np

import gestalt

PROFILE = [(0.0, 0.0), (0.6, 0.0), (1.0, 0.3), (1.2, 1.0), (0.7, 2.0), (0.45, 2.6), (0.65, 3.0)]


def main(argv=None):
    parser = argparse.ArgumentParser(description="A vase by revolution of a spline profile (STL + SVG).")
    parser.add_argument("--out", default="out", help="output directory (default out)")
    parser.add_argument("--tolerance", type=float, default=1e-3, help="chordal tolerance (default 1e-3)")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    profile = gestalt.Nurbs2.from_bspline(gestalt.interpolate_cubic_spline(np.array(PROFILE)).to_bspline())
    # The default 30° angle limit beside the chordal one: the rim, where the cap meets the wall,
    # is a crease between patches (a feature edge), so it costs no refinement.
    vase = gestalt.revolve(profile, tolerance=gestalt.Tolerance(chordal=args.tolerance))
    report = gestalt.validate(vase.mesh)
    gestalt.write_mesh(vase.mesh, os.path.join(args.out, "vase.stl"))
    gestalt.render(vase.mesh, os.path.join(args.out, "vase.svg"), view="front", style="hidden-line")
    print(f"vase: triangles {vase.mesh.triangle_count}, bound {vase.chordal_error:.3e}, "
          f"volume {gestalt.signed_volume(vase.mesh):.6f}, valid solid {'yes' if report.valid_solid else 'no'}")
    return 0 if report.valid_solid else 1


if __name__ == "__main__":
    raise SystemExit(main())
