#!/usr/bin/env python3
"""A Catmull–Clark cage and its limit surface (OpenSubdiv).

    python3 examples/subdivision_cage.py [--out DIR] [--tolerance T]

The cage is a coarse quad torus (8 x 4 quads, major radius 2, minor 0.7): its Catmull–Clark
limit surface is a smooth ring of genus 1. Writes DIR/subdivision_cage.stl (the cage, triangulated)
and DIR/subdivision_limit.stl (the limit surface to the tolerance) and prints one line.
"""
import argparse
import math
import os

import gestalt


def torus_cage(n=8, m=4, major=2.0, minor=0.7):
    """A quad torus cage: n segments around z, m around the tube, faces counter-clockwise outside."""
    positions, faces = [], []
    for i in range(n):
        a = 2 * math.pi * i / n
        for j in range(m):
            b = 2 * math.pi * j / m
            r = major + minor * math.cos(b)
            positions.append((r * math.cos(a), r * math.sin(a), minor * math.sin(b)))
    for i in range(n):
        for j in range(m):
            v = lambda ii, jj: (ii % n) * m + (jj % m)  # noqa: E731
            faces.append([v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)])
    return gestalt.PolygonMesh(positions, faces)


def main(argv=None):
    parser = argparse.ArgumentParser(description="A Catmull-Clark cage and its limit surface (STL).")
    parser.add_argument("--out", default="out", help="output directory (default out)")
    parser.add_argument("--tolerance", type=float, default=1e-3, help="chordal tolerance (default 1e-3)")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    cage = torus_cage()
    limit = gestalt.subdivision_limit(cage, gestalt.Tolerance.chordal_only(args.tolerance))
    topo = gestalt.topology(limit.mesh)
    report = gestalt.validate(limit.mesh)
    gestalt.write_mesh(cage.triangulated(), os.path.join(args.out, "subdivision_cage.stl"))
    gestalt.write_mesh(limit.mesh, os.path.join(args.out, "subdivision_limit.stl"))
    print(f"subdivision: cage {cage.vertex_count} vertices {cage.face_count} faces, limit triangles "
          f"{limit.mesh.triangle_count}, bound {limit.chordal_error:.3e}, genus {topo.genus}, "
          f"valid solid {'yes' if report.valid_solid else 'no'}")
    return 0 if report.valid_solid else 1


if __name__ == "__main__":
    raise SystemExit(main())
