#!/usr/bin/env python3
"""A firework (lecture 8.3.3: particles that create new particles and vanish): rockets launched
1.25 per second burst, when they die, into 250 stars each, which glow white, orange, red and fade
to black as they age; the streaks are drawn the lecture's way, each adding its colour to the
pixels it crosses.

    python3 examples/firework.py [--out DIR] [--times T,T,...] [--size WxH]

Writes DIR/firework_<t>.png for each time (default 2.5, 4, 6 s) and prints one line per frame
with the number of stars and rockets alive.
"""
import argparse
import math
import os

import gestalt


def system(seed=0):
    rockets = gestalt.ParticleEmitter(rate=1.25, start=0, stop=3600, spread=0.2, speed=30.0, speed_jitter=0.08,
                                      lifetime=1.7, lifetime_jitter=0.15)
    stars = gestalt.ParticleEmitter(parent=0, burst=250, spread=math.pi, speed=8.0, speed_jitter=0.15, lifetime=1.6,
                                    lifetime_jitter=0.35)
    return gestalt.ParticleSystem([rockets, stars], drag=0.4, seed=seed)


def main(argv=None):
    parser = argparse.ArgumentParser(description="A particle firework rendered as PNG frames.")
    parser.add_argument("--out", default="out", help="output directory (default out)")
    parser.add_argument("--times", default="2.5,4,6", help="frame times in seconds (default 2.5,4,6)")
    parser.add_argument("--size", default="640x480", help="picture size WxH (default 640x480)")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    width, height = (int(v) for v in args.size.split("x"))
    fw = system()
    for t in (float(v) for v in args.times.split(",")):
        frame = fw.frame(t, shutter=0.12)
        path = os.path.join(args.out, f"firework_{t:05.2f}.png")
        gestalt.render_particles(frame, path, box=((-15, -15, 0), (15, 15, 40)), view="0,-1,0.05",
                                 size=(width, height), intensity=0.9)
        stars = sum(1 for e in frame.emitters if e == 1)
        print(f"firework: t {t:.2f} s, stars {stars}, rockets {len(frame) - stars}, steps {frame.steps} -> {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
