#!/usr/bin/env python3
"""The lecture's scooter (4.3, Tretroller/roller.c) as a hierarchical, animated scene.

    python3 examples/scooter.py [--out DIR] [--frames N] [--size WxH]

Every part is the unit cube [-0.5, 0.5]^3 stretched and moved into place with a transform stack,
as roller.c does with glPushMatrix / glTranslated / glRotated / glScaled / glPopMatrix: a
spoke-and-tyre unit (a spoke and a piece of tyre), a wheel of n units each turned by 360/n
degrees further, the steering group (front wheel, fork, stem, handlebar) turning about the
vertical axis, the deck and its struts, and the rear wheel. Time (the lecture's "Minuten")
turns both wheels by -minutes degrees and the steering group by -0.2 minutes degrees. The
lecture's y is up; a root transform turns y up into the renderer's z up.
Writes DIR/scooter_NN.svg (hidden-line) and DIR/scooter_NN.png (shaded) for N frames (default 4)
over minutes 0..90 and prints one line per frame.
"""
import argparse
import os

import gestalt

UNIT_CUBE = gestalt.mesh_shape(gestalt.box(1.0, center=True))


def cube(scene, stack, name):
    """glutSolidCube(1.0) under the current matrix."""
    scene.add(UNIT_CUBE, stack.top, name)


def spoke_and_tyre(scene, stack, name):
    """zeichneSpeicheReifen: a spoke from the hub to radius 1 and a piece of tyre at radius 1."""
    with stack.pushed():
        stack.translate((0.0, 0.5, 0.0))
        stack.scale((0.02, 1.0, 0.02))
        cube(scene, stack, name + "-spoke")
    with stack.pushed():
        stack.translate((0.0, 1.0, 0.0))
        stack.scale((0.3, 0.15, 0.1))
        cube(scene, stack, name + "-tyre")


def wheel(scene, stack, spokes, name):
    """zeichneRad: `spokes` units, each turned 360 / spokes degrees further about the hub (z)."""
    with stack.pushed():
        for k in range(spokes):
            stack.rotate_degrees(360.0 / spokes, (0.0, 0.0, 1.0))
            spoke_and_tyre(scene, stack, f"{name}-{k}")


def box(scene, stack, translate, scale, name):
    with stack.pushed():
        stack.translate(translate)
        stack.scale(scale)
        cube(scene, stack, name)


def steering_group(scene, stack, minutes):
    """zeichneLenkergruppe: the front wheel (turning), the fork's two struts and crown, stem, handlebar."""
    with stack.pushed():
        stack.rotate_degrees(-minutes, (0.0, 0.0, 1.0))
        stack.scale((0.6, 0.6, 1.8))
        wheel(scene, stack, 16, "front")
    box(scene, stack, (0.0, 0.35, -0.2), (0.1, 0.8, 0.05), "fork-left")
    box(scene, stack, (0.0, 0.35, 0.2), (0.1, 0.8, 0.05), "fork-right")
    box(scene, stack, (0.0, 0.775, 0.0), (0.1, 0.05, 0.45), "fork-crown")
    box(scene, stack, (0.0, 1.55, 0.0), (0.08, 1.5, 0.08), "stem")
    box(scene, stack, (0.0, 2.3, 0.0), (0.06, 0.06, 1.2), "handlebar")


def scooter(minutes):
    """zeichneRoller(minutes) as a Scene: (scene, stack depth at the end, which must be 0)."""
    scene = gestalt.Scene()
    stack = gestalt.TransformStack()
    stack.rotate_degrees(90.0, (1.0, 0.0, 0.0))  # the lecture's y up -> z up
    with stack.pushed():
        stack.rotate_degrees(minutes * -0.2, (0.0, 1.0, 0.0))
        steering_group(scene, stack, minutes)
    box(scene, stack, (1.8, 0.0, 0.0), (2.0, 0.1, 0.4), "deck")
    box(scene, stack, (0.45, 0.35, 0.0), (0.7, 0.1, 0.12), "neck")
    box(scene, stack, (3.2, 0.2, 0.0), (0.9, 0.06, 0.1), "rear-strut")
    box(scene, stack, (3.65, 0.0, -0.16), (0.1, 0.1, 0.05), "axle-left")
    box(scene, stack, (3.65, 0.0, 0.16), (0.1, 0.1, 0.05), "axle-right")
    with stack.pushed():
        stack.translate((3.65, 0.0, 0.0))
        stack.rotate_degrees(minutes * -1.0, (0.0, 0.0, 1.0))
        stack.scale((0.6, 0.6, 1.2))
        wheel(scene, stack, 32, "rear")
    return scene, stack.depth


def main(argv=None):
    parser = argparse.ArgumentParser(description="The lecture's scooter as animated SVG and PNG frames.")
    parser.add_argument("--out", default="out", help="output directory (default out)")
    parser.add_argument("--frames", type=int, default=4, help="frames over minutes 0..90 (default 4)")
    parser.add_argument("--size", default="640x400", help="picture size WxH (default 640x400)")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    width, height = (int(v) for v in args.size.split("x"))
    for n in range(args.frames):
        minutes = 90.0 * n / max(1, args.frames - 1)
        scene, depth = scooter(minutes)
        base = os.path.join(args.out, f"scooter_{n:02d}")
        gestalt.render_scene(scene, base + ".svg", view="0.4,-1,0.35", style="hidden-line", size=(width, height))
        gestalt.render_scene(scene, base + ".png", view="0.4,-1,0.35", style="shaded", size=(width, height))
        print(f"scooter: frame {n}, minutes {minutes:.1f}, parts {scene.geometry_count}, stack depth after {depth}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
