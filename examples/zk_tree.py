#!/usr/bin/env python3
"""The lecture's zK grammar (8.3.2) and a parametric, conditional tree, with leaves placed by a
Python callable per symbol.

    python3 examples/zk_tree.py [--out DIR] [--iterations N] [--seed S]

zK: the bud K dies, flowers (B), makes a leaf (I), grows (zK), or branches to the left ((K)zK),
the right ([K]zK) or both ((K)[K]zK), chosen per bud by a hash of the seed and its path; ( ) is a
branch to the left as the lecture reads it. The turtle draws z as a segment; a Python function
places a leaf mesh at every I (and at every bud K still open) and a blossom at every B. The parametric tree: A(l): l > 0.2 ->
F(l)[+(40)A(l*0.75)][-(30)A(l*0.8)] (branches shrink until they are short). Writes
DIR/zk_tree.stl, DIR/zk_tree.png, DIR/parametric_tree.stl and DIR/parametric_tree.svg.
"""
import argparse
import os

import gestalt

ZK_RULES: list[str | tuple[str, float]] = [
    ("K -> ", 0.2), ("K -> B", 0.3), ("K -> I", 0.5), ("K -> zK", 1.0),
    ("K -> (K)zK", 1.0), ("K -> [K]zK", 1.0), ("K -> (K)[K]zK", 1.5),
]


def leaf():
    """A small diamond in the turtle's heading-left plane."""
    return gestalt.Mesh([[0.0, 0.0, 0.0], [0.3, 0.12, 0.0], [0.6, 0.0, 0.0], [0.3, -0.12, 0.0]], [[0, 1, 2], [0, 2, 3]])


def main(argv=None):
    parser = argparse.ArgumentParser(description="The zK grammar and a parametric tree (STL, PNG, SVG).")
    parser.add_argument("--out", default="out", help="output directory (default out)")
    parser.add_argument("--iterations", type=int, default=7, help="zK generations (default 7)")
    parser.add_argument("--seed", type=int, default=9, help="seed of the choices (default 9)")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    zk = gestalt.ParametricLSystem("zK", ZK_RULES, paren_branches=True, seed=args.seed)
    word = zk.derive(args.iterations)
    placed = {"leaves": 0, "blossoms": 0, "buds": 0}

    def put(kind, geometry):
        def action(turtle):
            placed[kind] += 1
            turtle.instance(geometry, 0.8 if kind == "leaves" else 0.5)
        return action

    drawing = gestalt.interpret(word, {"I": put("leaves", 0), "B": put("blossoms", 1), "K": put("buds", 0)}, base="zk", angle=35,
                                heading=(0, 0, 1), up=(0, -1, 0), width=0.08, step_scale=0.85, width_scale=0.75)
    tubes = gestalt.turtle_tubes(drawing.path, gestalt.Tolerance.chordal_only(5e-3))
    blossom = gestalt.sphere(0.25, 0.02).mesh
    leaves = drawing.instance_mesh([leaf(), blossom])
    gestalt.render([tubes.mesh, leaves], os.path.join(args.out, "zk_tree.png"), view="front", style="shaded",
                   colors=["#8b5a2b", "#2e8b57"])
    mesh = tubes.mesh
    mesh.append(leaves)
    gestalt.write_mesh(mesh, os.path.join(args.out, "zk_tree.stl"))
    tree = gestalt.ParametricLSystem("A(1)", ["A(l): l > 0.2 -> F(l)[+(40)A(l*0.75)][-(30)A(l*0.8)]"])
    pword = tree.derive(12)
    pdraw = gestalt.interpret(pword, heading=(0, 0, 1), up=(0, -1, 0), width=0.02)
    ptubes = gestalt.turtle_tubes(pdraw.path, gestalt.Tolerance.chordal_only(2e-3))
    gestalt.write_mesh(ptubes.mesh, os.path.join(args.out, "parametric_tree.stl"))
    gestalt.render(ptubes.mesh, os.path.join(args.out, "parametric_tree.svg"), view="front", style="hidden-line")
    print(f"zK: seed {args.seed}, {args.iterations} generations, word {len(word)} symbols, segments "
          f"{drawing.path.segment_count}, leaves {placed['leaves']}, blossoms {placed['blossoms']}, buds {placed['buds']}; "
          f"parametric tree: "
          f"{pdraw.path.segment_count} segments")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
