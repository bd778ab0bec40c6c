"""FreeCAD's hidden-line projection (TechDraw.projectEx: OpenCASCADE HLRBRep on the exact B-rep)
beside ours, from view (1, 1, 1), in one run.

Ours is timed by bench_render_hlr (the drawing `gestalt render --view 1,1,1 --style hidden-dashed
--size 1000x1000` makes: framing, edges, hidden-line removal, SVG text) on
  - OpenCASCADE's tessellation of the same shape to 1e-3 of its bounding-box diagonal (written
    to an OFF file), and
  - our own tessellation (`bench_render_hlr --ours --save DIR`: kernel/mesh primitives at
    chordal 1e-3 of the size, combined by kernel/csg, built once, saved and then timed from
    the file like the others, so an older build draws exactly the same mesh).
FreeCAD's time is only the projection (no SVG).

Run with FreeCAD's interpreter:
  freecadcmd bench/freecad_hlr.py
Environment:
  GESTALT_HLR_BENCH   bench_render_hlr to time (default build/bench/bench_render_hlr)
  GESTALT_HLR_BEFORE  a second bench_render_hlr (an older build) timed in the same run, for
                      before/after figures; its SVG is compared with the first one's by hash
  GESTALT_HLR_RUNS    best of (default 3); GESTALT_HLR_125=1 adds the 125-sphere union
  With the gestalt module on PYTHONPATH, gestalt.render (the whole path, file written) is timed too.
"""
import os
import subprocess
import tempfile
import time

import FreeCAD
import Part
import TechDraw

try:
    import gestalt
except ImportError:
    gestalt = None

V = FreeCAD.Vector
RUNS = int(os.environ.get("GESTALT_HLR_RUNS", "3"))
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BENCH = os.environ.get("GESTALT_HLR_BENCH", os.path.join(REPO, "build", "bench", "bench_render_hlr"))
BEFORE = os.environ.get("GESTALT_HLR_BEFORE")


def sphere_minus_cylinders():
    sphere = Part.makeSphere(1.0)
    cyls = []
    for axis in (V(0, 0, 1), V(0, 1, 0), V(1, 0, 0)):
        cyls.append(Part.makeCylinder(0.5, 3.0, axis * -1.5, axis))
    return sphere.cut(cyls)


def fused_spheres(n):
    spheres = [Part.makeSphere(1.0, V(1.5 * i, 1.5 * j, 1.5 * k)) for i in range(n) for j in range(n) for k in range(n)]
    return spheres[0].multiFuse(spheres[1:]).removeSplitter()


def best(f):
    t = float("inf")
    out = None
    for _ in range(RUNS):
        t0 = time.perf_counter()
        out = f()
        t = min(t, time.perf_counter() - t0)
    return t, out


def write_off(path, points, facets):
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(points), len(facets)))
        for p in points:
            out.write("%.17g %.17g %.17g\n" % (p.x, p.y, p.z))
        for f in facets:
            out.write("3 %d %d %d\n" % tuple(f))


def run_bench(binary, args):
    """{case name: (triangles, seconds, svg hash)} from one bench_render_hlr run."""
    text = subprocess.run([binary, "--runs", str(RUNS)] + args, check=True, capture_output=True, text=True).stdout
    cases = {}
    for line in text.splitlines():
        w = line.split()
        if w and w[0] == "case":
            cases[w[1]] = (int(w[3]), float(w[5]), w[7] if len(w) > 7 else "")
    return cases


def main():
    cases = [("sphere - 3 cylinders", "ours:sphere-3-cylinders", sphere_minus_cylinders),
             ("27 fused spheres", "ours:27-spheres", lambda: fused_spheres(3))]
    if os.environ.get("GESTALT_HLR_125") == "1":
        cases.append(("125 fused spheres", None, lambda: fused_spheres(5)))
    out_dir = tempfile.mkdtemp(prefix="freecad_hlr_")
    print("FreeCAD %s, view (1,1,1), best of %d; ours: %s%s" % (
        ".".join(FreeCAD.Version()[:3]), RUNS, BENCH, (" (before: %s)" % BEFORE) if BEFORE else ""))
    rows = []
    files = []
    for name, ours_case, build in cases:
        shape = build()
        fc_s, proj = best(lambda: TechDraw.projectEx(shape, V(1, 1, 1)))
        points, facets = shape.tessellate(1e-3 * shape.BoundBox.DiagonalLength)
        path = os.path.join(out_dir, name.replace(" ", "_") + ".off")
        write_off(path, points, facets)
        files.append(path)
        py_s = None
        if gestalt is not None:
            mesh = gestalt.Mesh([(p.x, p.y, p.z) for p in points], [tuple(f) for f in facets])
            svg = os.path.join(out_dir, name.replace(" ", "_") + ".svg")
            py_s, _ = best(lambda: gestalt.render(mesh, svg, view="1,1,1", style="hidden-dashed", size=(1000, 1000)))
        rows.append((name, "OpenCASCADE", path, fc_s, py_s))
        if ours_case:
            rows.append((name, "ours", os.path.join(out_dir, ours_case[len("ours:"):] + ".off"), fc_s, None))
    # Our shapes are built once (by the first build's CSG) and saved, so both builds draw the
    # same meshes.
    run_bench(BENCH, ["--ours", "--save", out_dir])
    files += [r[2] for r in rows if r[1] == "ours"]
    after = run_bench(BENCH, ["--mesh"] + files)
    before = run_bench(BEFORE, ["--mesh"] + files) if BEFORE else {}
    print("| %-22s | %-12s | %9s | %10s | %10s | %10s | %7s | %10s | %10s |" % (
        "shape", "tessellation", "triangles", "freecad_s", "before_s", "after_s", "speedup", "fc/after", "same lines"))
    print("|%s|" % "|".join("-" * w for w in (24, 14, 11, 12, 12, 12, 9, 12, 12)))
    for name, tess, key, fc_s, py_s in rows:
        tri, after_s, after_hash = after[key]
        b = before.get(key)
        before_s = "%10.4f" % b[1] if b else "%10s" % "-"
        speedup = "%7.2f" % (b[1] / after_s) if b else "%7s" % "-"
        same = ("yes" if b[2] == after_hash else "NO") if b else "-"
        print("| %-22s | %-12s | %9d | %10.4f | %s | %10.4f | %s | %10.2f | %10s |" % (
            name, tess, tri, fc_s, before_s, after_s, speedup, fc_s / after_s, same))
        if py_s is not None:
            print("|   (gestalt.render from Python, SVG file written: %.4f s)" % py_s)
    print("Files in", out_dir)


main()
