"""Issue 4's CSG benchmark parts in one run by all three programs: FreeCAD's booleans
(OpenCASCADE, exact B-rep, in this interpreter), gestalt (bench/csg_bench.cpp, run as a child)
and, where `openscad` is installed, OpenSCAD 2021.01 (bench_csg --openscad runs it on the same
parts: wall time of `openscad -o x.stl`, 120 s limit).

Run with FreeCAD's interpreter:
  freecadcmd bench/freecad_csg.py
Environment:
  GESTALT_CSG_BENCH   bench_csg to run for our figures (default build/bench/bench_csg); its
                      rows are matched to these cases by name; GESTALT_CSG_BENCH=none skips it
  GESTALT_CSG_OPENSCAD=0  leaves OpenSCAD out (default: run it when `openscad` is on PATH)
  GESTALT_CSG_1000=1  adds the union of 1000 spheres (FreeCAD needs ~15 s; bench_csg --1000)
  GESTALT_CSG_RUNS    best of (default 1)
  GESTALT_CSG_MESH=1  also tessellates FreeCAD's result at the chordal error of OpenSCAD's $fn
                      polygons, r (1 - cos(pi / fn)) ("+ mesh" column; slow: 13 min for the
                      $fn=128 case, and OpenCASCADE makes 10-60x the triangles needed)
FreeCAD's time is the boolean on the exact B-rep, the figure its users see; gestalt's is
bench_csg's (booleans and the exit to a checked double mesh). The parts are those of bench/csg_bench.cpp: sphere - 3 orthogonal
cylinders, unions of unit spheres on a 1.5 grid, the Menger sponge, and the gear (a disc of
radius 10 and height 2 with 48 box teeth, minus 6 holes and an axle hole).
"""
import math
import os
import shutil
import subprocess
import time

import FreeCAD
import Part

V = FreeCAD.Vector
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BENCH = os.environ.get("GESTALT_CSG_BENCH", os.path.join(REPO, "build", "bench", "bench_csg"))
RUNS = int(os.environ.get("GESTALT_CSG_RUNS", "1"))
OPENSCAD = os.environ.get("GESTALT_CSG_OPENSCAD", "1") == "1" and shutil.which("openscad") is not None
Z = V(0, 0, 1)


def sphere_minus_cylinders():
    cyls = [Part.makeCylinder(0.5, 3.0, axis * -1.5, axis) for axis in (V(0, 0, 1), V(0, 1, 0), V(1, 0, 0))]
    return Part.makeSphere(1.0).cut(cyls)


def spheres(n):
    s = [Part.makeSphere(1.0, V(1.5 * i, 1.5 * j, 1.5 * k)) for i in range(n) for j in range(n) for k in range(n)]
    return s[0].multiFuse(s[1:]).removeSplitter()


def sponge(level):
    side = 3.0 ** level
    bars = []
    for k in range(1, level + 1):
        cell = side / 3.0 ** k
        n = 3 ** (k - 1)
        for i in range(n):
            for j in range(n):
                a, b, hole = i, j, False
                while a > 0 or b > 0:
                    hole = hole or (a % 3 == 1 and b % 3 == 1)
                    a, b = a // 3, b // 3
                if hole:
                    continue
                lo = ((3 * i + 1) * cell, (3 * j + 1) * cell)
                bars.append(Part.makeBox(cell, cell, side + 2, V(lo[0], lo[1], -1)))
                bars.append(Part.makeBox(cell, side + 2, cell, V(lo[0], -1, lo[1])))
                bars.append(Part.makeBox(side + 2, cell, cell, V(-1, lo[0], lo[1])))
    return Part.makeBox(side, side, side).cut(bars).removeSplitter()


def gear():
    teeth = []
    for k in range(48):
        t = Part.makeBox(1.2, 0.8, 2.0, V(9.5, -0.4, 0))
        t.rotate(V(0, 0, 0), Z, 7.5 * k)
        teeth.append(t)
    body = Part.makeCylinder(10.0, 2.0).multiFuse(teeth)
    holes = [Part.makeCylinder(1.5, 4.0, V(6 * math.cos(math.radians(60 * j)), 6 * math.sin(math.radians(60 * j)), -1))
             for j in range(6)]
    holes.append(Part.makeCylinder(2.0, 4.0, V(0, 0, -1)))
    return body.cut(holes).removeSplitter()


def sagitta(r, fn):
    return r * (1 - math.cos(math.pi / fn))


# (name as bench_csg prints it, builder, chordal error of the matching $fn mesh)
CASES = [("sphere - 3 cylinders, $fn=%d" % fn, sphere_minus_cylinders, sagitta(0.5, fn)) for fn in (32, 64, 128)]
CASES += [("union of %d spheres, $fn=%d" % (n ** 3, fn), (lambda n=n: spheres(n)), sagitta(1.0, fn))
          for n, fn in ((3, 16), (3, 32), (5, 16), (5, 32))]
if os.environ.get("GESTALT_CSG_1000") == "1":
    CASES.append(("union of 1000 spheres, $fn=16", lambda: spheres(10), sagitta(1.0, 16)))
CASES += [("Menger sponge, level 3", lambda: sponge(3), 0.01), ("gear, 48 teeth, 7 holes", gear, sagitta(1.5, 64))]


def best(f):
    t, out = float("inf"), None
    for _ in range(RUNS):
        t0 = time.perf_counter()
        out = f()
        t = min(t, time.perf_counter() - t0)
    return t, out


def ours():
    """{case name: (gestalt seconds, OpenSCAD cell)} from one bench_csg run; its rows are
    | name | 0.123 s | 0.120 s | triangles | peak MB | valid | openscad: "1.01 s  46 MB  3x",
    "> 120 s (timeout), > 9x" or "-"."""
    if BENCH == "none" or not os.path.exists(BENCH):
        return {}
    args = [BENCH] + (["--1000"] if os.environ.get("GESTALT_CSG_1000") == "1" else []) + (["--openscad"] if OPENSCAD else [])
    text = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    rows = {}
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 7 and cells[1].endswith(" s"):
            try:
                rows[cells[0]] = (float(cells[1][:-2]), cells[6])
            except ValueError:
                pass
    return rows


def openscad_seconds(cell):
    """OpenSCAD's wall seconds from bench_csg's cell, or (limit, True) where it timed out."""
    words = cell.split()
    if not words or words[0] == "-":
        return None, False
    if words[0] == ">":
        return float(words[1]), True
    return float(words[0]), False


def main():
    gestalt = ours()
    print("FreeCAD %s (OpenCASCADE booleans on the exact B-rep), best of %d; gestalt: %s; OpenSCAD: %s" % (
        ".".join(FreeCAD.Version()[:3]), RUNS, BENCH if gestalt else "not run", "run by bench_csg" if OPENSCAD else "not run"))
    print("| %-34s | %10s | %10s | %9s | %14s | %10s | %12s | %10s | %11s |" % (
        "case", "freecad s", "+ mesh s", "triangles", "volume", "gestalt s", "openscad s", "freecad/us", "openscad/us"))
    print("|%s|" % "|".join("-" * w for w in (36, 12, 12, 11, 16, 12, 14, 12, 13)))
    for name, build, chordal in CASES:
        t, shape = best(build)
        facets, mesh_s = [], float("nan")
        if os.environ.get("GESTALT_CSG_MESH") == "1":
            t0 = time.perf_counter()
            _, facets = shape.tessellate(chordal)
            mesh_s = time.perf_counter() - t0
        ours_s, scad_cell = gestalt.get(name, (None, "-"))
        scad_s, timed_out = openscad_seconds(scad_cell)
        more = "> " if timed_out else ""
        scad = "%12s" % ("%s%.2f" % (more, scad_s) if scad_s else "-")
        ratio = "%10.1f" % (t / ours_s) if ours_s else "%10s" % "-"
        scad_ratio = "%11s" % ("%s%.1f" % (more, scad_s / ours_s) if ours_s and scad_s else "-")
        print("| %-34s | %10.3f | %10.3f | %9d | %14.8f | %10s | %s | %s | %s |" % (
            name, t, t + mesh_s, len(facets), shape.Volume, "%10.3f" % ours_s if ours_s else "-", scad, ratio, scad_ratio))
        print(flush=True, end="")
        assert shape.isValid(), name

main()
