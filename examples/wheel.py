#!/usr/bin/env python3
"""The main job in Python: the lecture's wheel (section 4.3, zeichneRad / zeichneSpeicheReifen).

    python3 examples/wheel.py [--spokes N] [--out DIR]

The same wheel as examples/wheel.cpp, built the same way: a hub (cylinder) and, for each of
N spoke/tyre units, two unit cubes [-0.5, 0.5]^3 scaled and then moved with a TransformStack
(the transforms of a part are given in reverse order of their effect, as with OpenGL's matrix
stack); the wheel turns by 360/N degrees before each unit and keeps turning. Writes
DIR/wheel.stl, DIR/wheel.obj and DIR/wheel.ply (binary STL and PLY), draws DIR/wheel.svg
(hidden-line) and DIR/wheel.png (shaded) and prints the summary of `gestalt info`. The parts
are united into one Solid and the axle hole subtracted: a valid solid of genus N + 1.

Needs the module on the path: PYTHONPATH=<build>/python. Uses no numpy, so it also runs under
a Python without numpy.
"""
import argparse
import math
import os
import sys

import gestalt

Z_AXIS = (0.0, 0.0, 1.0)


def wheel_parts(spokes=16):
    """The hub and, per unit, a spoke and a piece of tyre: each a gestalt.Mesh (lecture 4.3)."""
    if not 3 <= spokes <= 10000:
        raise gestalt.InvalidInput("--spokes must be between 3 and 10000")
    unit_cube = gestalt.box((1.0, 1.0, 1.0), center=True)
    parts = [gestalt.cylinder(0.15, 0.3, gestalt.Tolerance.chordal_only(1e-3), center=True).mesh]  # the hub
    # Neighbouring tyre pieces overlap by 0.02 outside: meeting at their corners they would leave
    # corners ~1e-16 apart, which STL's float32 welds into a non-manifold mesh (examples/wheel.cpp).
    tyre_length = 2 * 1.075 * math.tan(math.pi / spokes) + 0.02
    stack = gestalt.TransformStack()
    for _ in range(spokes):
        stack.rotate_degrees(360.0 / spokes, Z_AXIS)
        with stack.pushed():  # the spoke: 0.02 thick, from the axis to radius 1
            stack.translate((0.0, 0.5, 0.0))
            stack.scale((0.02, 1.0, 0.02))
            parts.append(unit_cube.transformed(stack.top))
        with stack.pushed():  # the piece of tyre at radius 1
            stack.translate((0.0, 1.0, 0.0))
            stack.scale((tyre_length, 0.15, 0.1))
            parts.append(unit_cube.transformed(stack.top))
    return parts


def build_wheel(spokes=16):
    """The wheel as one gestalt.Solid: hub + spokes + tyre - axle hole."""
    parts = [gestalt.Solid(m) for m in wheel_parts(spokes)]
    axle_hole = gestalt.Solid(gestalt.cylinder(0.05, 0.4, gestalt.Tolerance.chordal_only(1e-3), center=True).mesh)
    return gestalt.union_all(parts) - axle_hole


def main(argv=None):
    parser = argparse.ArgumentParser(description="The lecture's wheel (section 4.3) as STL, OBJ and PLY, drawn as SVG and PNG.")
    parser.add_argument("--spokes", type=int, default=16, help="number of spoke/tyre units (default 16)")
    parser.add_argument("--out", default="out", help="output directory (default out)")
    args = parser.parse_args(argv)
    try:
        wheel = build_wheel(args.spokes).to_mesh()
        os.makedirs(args.out, exist_ok=True)
        for ext in ("stl", "obj", "ply"):
            gestalt.write_mesh(wheel, os.path.join(args.out, "wheel." + ext))
        gestalt.render(wheel, os.path.join(args.out, "wheel.svg"), style="hidden-line")
        gestalt.render(wheel, os.path.join(args.out, "wheel.png"), style="shaded")
    except gestalt.Error as e:
        print(f"wheel.py: {e}", file=sys.stderr)
        return 2
    print(f"wheel with {args.spokes} spokes -> {args.out}/wheel.{{stl,obj,ply,svg,png}}")
    print(gestalt.info_text(wheel), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
