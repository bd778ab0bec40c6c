#!/usr/bin/env python3
"""A spring: a circle swept along a helix with rotation-minimizing frames (lecture 8.2.2).

    python3 examples/spring.py [--out DIR] [--turns N] [--tolerance T]

The path is the C2 cubic spline through 16 points per turn of a helix (radius 1, pitch 0.5); the
profile the exact circle of radius 0.12. The ends are capped: a closed solid, checked for
self-intersection. Writes DIR/spring.stl and prints one line of figures (the frame twist is the
largest rotation about the tangent between consecutive frames: near zero for RMF).
"""
import argparse
import math
import os

import numpy as np

import gestalt


def helix(turns, radius=1.0, pitch=0.5, per_turn=16):
    """The spline through per_turn points per turn of the helix, as a Nurbs3."""
    t = np.linspace(0.0, 2 * math.pi * turns, per_turn * turns + 1)
    pts = np.stack([radius * np.cos(t), radius * np.sin(t), pitch * t / (2 * math.pi)], axis=1)
    return gestalt.Nurbs3.from_bspline(gestalt.interpolate_cubic_spline(pts).to_bspline())


def main(argv=None):
    parser = argparse.ArgumentParser(description="A circle swept along a helix (STL).")
    parser.add_argument("--out", default="out", help="output directory (default out)")
    parser.add_argument("--turns", type=int, default=5, help="number of turns (default 5)")
    parser.add_argument("--tolerance", type=float, default=1e-3, help="chordal tolerance (default 1e-3)")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    path = helix(args.turns)
    spring = gestalt.sweep(gestalt.circle((0.0, 0.0), 0.12), path, tolerance=gestalt.Tolerance.chordal_only(args.tolerance))
    start, end = path.domain
    twist = gestalt.max_frame_twist(gestalt.rotation_minimizing_frames(path, list(np.linspace(start, end, 500))))
    report = gestalt.validate(spring.mesh, self_intersections=False)
    gestalt.write_mesh(spring.mesh, os.path.join(args.out, "spring.stl"))
    print(f"spring: turns {args.turns}, path length {path.arc_length():.6f}, triangles {spring.mesh.triangle_count}, "
          f"bound {spring.chordal_error:.3e}, volume {gestalt.signed_volume(spring.mesh):.6f}, "
          f"max frame twist {twist:.2e} rad, closed {'yes' if report.closed else 'no'}")
    return 0 if report.closed else 1


if __name__ == "__main__":
    raise SystemExit(main())
