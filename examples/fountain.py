#!/usr/bin/env python3
"""A fountain (lecture 8.3.3): a jet of particles from a disc on a pedestal, falling back under
gravity with drag and a breeze, bouncing off the pedestal and the ground.

    python3 examples/fountain.py [--out DIR] [--frames N] [--fps F] [--size WxH]

Writes DIR/fountain_NNN.png (the colliders shaded and dimmed, each particle's streak over the
frame's shutter added into the pixels) and DIR/fountain_NNN.svg (the same as lines) for frames
0, 12, 24, ... up to N (default 48 at 24 fps). Each frame is computed on its own, without the
frames before it; the last one is recomputed and compared bitwise. Prints one line per frame.
"""
import argparse
import os

import gestalt


def scene():
    """The system and its colliders: a ground square and a pedestal 1 m high."""
    ground = gestalt.Mesh([[-2.5, -2.5, 0], [2.5, -2.5, 0], [2.5, 2.5, 0], [-2.5, 2.5, 0]], [[0, 1, 2], [0, 2, 3]])
    pedestal = gestalt.box([0.3, 0.3, 1.0]).translate([-0.15, -0.15, 0.0])
    jet = gestalt.ParticleEmitter(shape="disc", center=(0, 0, 1.02), radius=0.02, rate=4000, start=0, stop=3600,
                                  spread=0.22, speed=4.0, speed_jitter=0.05, lifetime=2.0, lifetime_jitter=0.15)
    system = gestalt.ParticleSystem([jet], drag=0.3, wind=(0.4, 0, 0), restitution=0.3, friction=0.2,
                                    colliders=[ground, pedestal])
    return system, [ground, pedestal]


def main(argv=None):
    parser = argparse.ArgumentParser(description="A particle fountain rendered as PNG and SVG frames.")
    parser.add_argument("--out", default="out", help="output directory (default out)")
    parser.add_argument("--frames", type=int, default=48, help="last frame (default 48)")
    parser.add_argument("--fps", type=float, default=24.0, help="frames per second (default 24)")
    parser.add_argument("--size", default="640x480", help="picture size WxH (default 640x480)")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    width, height = (int(v) for v in args.size.split("x"))
    system, colliders = scene()
    ramp = ["#c0e6ff", "#408cff", "#0d3399"]
    frames = {}
    for n in range(0, args.frames + 1, 12):
        frame = system.frame(n / args.fps, shutter=1 / args.fps)
        for ext in ("png", "svg"):
            gestalt.render_particles(frame, os.path.join(args.out, f"fountain_{n:03d}.{ext}"),
                                     box=((-2.5, -2.5, 0), (2.5, 2.5, 2.2)), view="1,-1.4,0.6", size=(width, height),
                                     meshes=colliders, ramp=ramp, intensity=0.25)
        print(f"fountain: frame {n:3d}, t {frame.time:.3f} s, particles {len(frame)}, steps {frame.steps}")
        frames[n] = frame
    n = max(frames)
    frame = frames[n]
    again = system.frame(n / args.fps, shutter=1 / args.fps)
    same = (again.positions == frame.positions).all() and again.indices == frame.indices
    print(f"fountain: frame {n} recomputed alone is bitwise the same: {'yes' if same else 'NO'}")
    lowest = float(frame.positions[:, 2].min()) if len(frame) else 0.0
    print(f"fountain: lowest particle z {lowest:.3e} (the ground is z = 0)")
    return 0 if same and lowest >= 0.0 else 1


if __name__ == "__main__":
    raise SystemExit(main())
