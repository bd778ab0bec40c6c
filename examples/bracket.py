#!/usr/bin/env python3
"""An L-bracket with three holes, and a batch of its variants (gestalt.batch).

    python3 examples/bracket.py [--out DIR] [--variants N] [--workers W] [--scheduler ADDRESS]

bracket() is the part function: a base plate and an upright plate, each `thickness` thick, a
hole of diameter `hole_d` through the base twice and through the upright once (chordal
tolerance `tolerance`). bracket_volume() is its exact volume with true circles, which a
tessellated hole misses by less than the tolerance allows. The script makes N variants (width
and hole diameter varied) into DIR/brackets with STL files and a summary table, on a local
process pool (W processes) or on Dask at ADDRESS, and prints one line of figures.
"""
import argparse
import math
import os

import gestalt
import gestalt.batch


def bracket(width=40.0, depth=30.0, height=30.0, thickness=4.0, hole_d=6.0, tolerance=0.01):
    """The bracket's solid: base [0, width] x [0, depth] x [0, thickness], upright
    [0, width] x [0, thickness] x [0, height], holes centred in the free parts of the plates."""
    if not 0 < hole_d < min(depth - thickness, height - thickness, width / 2):
        raise ValueError(f"hole_d = {hole_d} does not fit the plates")
    base = gestalt.box([width, depth, thickness])
    upright = gestalt.box([width, thickness, height])
    hole = gestalt.cylinder(d=hole_d, h=3 * thickness, tolerance=tolerance, center=True)
    y = (depth + thickness) / 2
    z = (height + thickness) / 2
    holes = (hole.translate([width / 4, y, thickness / 2]) + hole.translate([3 * width / 4, y, thickness / 2]) +
             hole.rotate([90, 0, 0]).translate([width / 2, thickness / 2, z]))
    return base + upright - holes


def bracket_volume(width=40.0, depth=30.0, height=30.0, thickness=4.0, hole_d=6.0, tolerance=0.01):
    """The exact volume (true circles) and the most a hole tessellated within `tolerance` can
    change it: each hole's section lies between circles of radius r - t and r + t."""
    r = hole_d / 2
    exact = width * depth * thickness + width * thickness * (height - thickness) - 3 * math.pi * r * r * thickness
    return exact, 3 * math.pi * ((r + tolerance) ** 2 - r * r) * thickness


def variants(n):
    """n parameter rows: widths 30..60, hole diameters 3..8, an id per row."""
    return [{"id": f"b{i:03d}", "width": 30.0 + 30.0 * (i % 10) / 9, "hole_d": 3.0 + 5.0 * (i // 10 % 10) / 9}
            for i in range(n)]


def main(argv=None):
    parser = argparse.ArgumentParser(description="A batch of L-brackets (STL files and a summary table).")
    parser.add_argument("--out", default="out", help="output directory (default out)")
    parser.add_argument("--variants", type=int, default=20, help="how many variants (default 20)")
    parser.add_argument("--workers", type=int, default=None, help="local processes (0: a plain loop)")
    parser.add_argument("--scheduler", default=None, help="a Dask scheduler address (tcp://host:port)")
    args = parser.parse_args(argv)
    summary = gestalt.batch.run(bracket, variants(args.variants), os.path.join(args.out, "brackets"),
                                workers=args.workers, scheduler=args.scheduler)
    worst = 0.0
    for record in summary.records:
        if record["status"] != "ok":
            continue
        exact, bound = bracket_volume(**record["params"])
        worst = max(worst, abs(record["volume"] - exact) / bound)
    print(f"brackets: {summary.ok} ok, {len(summary.failed)} failed, {summary.resumed} resumed in {summary.seconds:.3g} s; "
          f"volume error at most {worst:.3f} of its bound")
    return 0 if not summary.failed and worst <= 1.0 else 1


if __name__ == "__main__":
    raise SystemExit(main())
