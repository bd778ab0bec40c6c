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
  With the gestalt module, the lines are compared too ("same lines" table): the length in model
  units of each class of line projectEx returns (visible and hidden: hard = sharp B-rep edges,
  smooth = tangent-continuous edges, seam, outline = silhouette; iso lines are not asked for)
  beside the length of each class of our hidden-line drawing of our own tessellation (the SVG
  of gestalt.render, view 1,1,1, 1000x1000), pixels divided by the framing camera's pixel scale.
  Our silhouette corresponds to its outline, our creases to its hard edges; we draw no line
  for its smooth or seam edges (they lie inside smooth regions of the mesh). Our class split
  differs from FreeCAD's by definition: an edge between a front- and a back-facing triangle is
  a silhouette for us even where it is a crease (so a cube's contour is drawn as outline).
  For the fused spheres the exact lengths are computed too (the "exact" table: outline and
  intersection circles of the exact spheres, sampled and ray-cast analytically; the same
  reference as tests/render/fused_spheres_lines_test.cpp).
"""
import math
import os
import re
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


# TechDraw.projectEx returns ten compounds in this order (FreeCAD's TechDraw/App/AppTechDrawPy.cpp).
PROJECT_EX = [("visible", "hard"), ("visible", "smooth"), ("visible", "seam"), ("visible", "outline"),
              ("visible", "iso"), ("hidden", "hard"), ("hidden", "smooth"), ("hidden", "seam"),
              ("hidden", "outline"), ("hidden", "iso")]
# Our class beside FreeCAD's: our silhouette ~ its outline, our crease ~ its hard edges.
OURS_FOR = {"outline": "silhouette", "hard": "crease"}
SIZE = (1000, 1000)
VIEW = (1.0, 1.0, 1.0)


def freecad_lengths(proj):
    """{(kind, class): length in model units} of projectEx's edges (in the projection plane)."""
    out = {}
    for (kind, cls), comp in zip(PROJECT_EX, proj):
        out[(kind, cls)] = sum(e.Length for e in comp.Edges) if comp is not None and not comp.isNull() else 0.0
    return out


def pixel_scale(mesh, width, height):
    """Pixels per model unit of the parallel framing camera render/framing.cc FrameBox builds for
    `mesh`: the same look-at and window half sizes, then measured from two projected points."""
    b = mesh.bounds()
    lo, hi = [float(x) for x in b.min], [float(x) for x in b.max]
    centre = [0.5 * (l + h) for l, h in zip(lo, hi)]
    radius = 0.5 * math.dist(lo, hi)
    n = math.sqrt(sum(v * v for v in VIEW))
    d = [v / n for v in VIEW]
    up = (0.0, 0.0, 1.0) if abs(d[2]) < 0.999 else (0.0, 1.0, 0.0)  # UpForViewDirection (nearly along z: +y)
    eye = [c + 2.0 * radius * x for c, x in zip(centre, d)]
    cam = gestalt.Camera.look_at(eye, centre, up)
    t = cam.camera_from_world
    corners = [t.point([hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2]]) for i in range(8)]
    grow = 1.0 / (1.0 - 2.0 * 0.05)
    hu = 0.5 * (max(c[0] for c in corners) - min(c[0] for c in corners)) * grow
    hv = 0.5 * (max(c[1] for c in corners) - min(c[1] for c in corners)) * grow
    cam.orthographic(hu, hv, 0.5 * radius, 3.5 * radius).viewport(width, height)
    # Two points one model unit apart across the view (perpendicular to it).
    side = [d[1] * up[2] - d[2] * up[1], d[2] * up[0] - d[0] * up[2], d[0] * up[1] - d[1] * up[0]]
    sn = math.sqrt(sum(v * v for v in side))
    p0 = cam.to_pixel(centre)
    p1 = cam.to_pixel([c + v / sn for c, v in zip(centre, side)])
    return math.hypot(p1[0] - p0[0], p1[1] - p0[1])


def svg_lengths(path):
    """{(kind, class): length in pixels} of the paths of a gestalt SVG (class="<kind> <class>")."""
    out = {}
    text = open(path).read()
    for kind, cls, d in re.findall(r'<path class="(\w+) (\w+)"[^>]*? d="([^"]*)"', text):
        total = 0.0
        for poly in d.split("M")[1:]:
            nums = [float(x) for x in poly.replace("L", " ").split()]
            pts = list(zip(nums[0::2], nums[1::2]))
            total += sum(math.dist(a, b) for a, b in zip(pts, pts[1:]))
        out[(kind, cls)] = out.get((kind, cls), 0.0) + total
    return out


def ours_lengths(off_path, out_dir):
    mesh = gestalt.read_mesh(off_path)
    svg = os.path.join(out_dir, os.path.basename(off_path)[:-4] + "-lines.svg")
    gestalt.render(mesh, svg, view=",".join("%g" % v for v in VIEW), style="hidden-dashed", size=SIZE)
    scale = pixel_scale(mesh, *SIZE)
    return {k: v / scale for k, v in svg_lengths(svg).items()}, scale


def exact_fused_sphere_lengths(n, view, samples=20000):
    """(visible, hidden) length, projected along `view`, of the lines of the union of unit
    spheres on an n^3 grid of spacing 1.5: outline circles and the circles where neighbours
    meet, each cut into `samples` arcs classified at their midpoints against the exact spheres."""
    import numpy as np
    d = np.array(view, float) / np.linalg.norm(view)
    centres = np.array([(1.5 * i, 1.5 * j, 1.5 * k) for i in range(n) for j in range(n) for k in range(n)], float)
    t = np.linspace(0.0, 2.0 * math.pi, samples + 1)

    def basis(axis):
        a = np.cross(axis, [0.3, 0.5, 0.7])
        a /= np.linalg.norm(a)
        return a, np.cross(axis, a)

    def add(centre, r, axis, own):
        a, b = basis(axis)
        p = centre + r * (np.outer(np.cos(t), a) + np.outer(np.sin(t), b))
        m = 0.5 * (p[1:] + p[:-1])
        on_surface = np.ones(len(m), bool)
        hidden = np.zeros(len(m), bool)
        for k, c in enumerate(centres):
            w = m - c
            bk = w @ d
            ck = (w * w).sum(1) - 1.0
            if k in own:
                hidden |= bk < -1e-12  # the ray leaves the sphere's surface inward
                continue
            on_surface &= ck > 0
            disc = bk * bk - ck
            hidden |= (disc > 0) & (-bk + np.sqrt(np.maximum(disc, 0.0)) > 1e-12)
        q = p - np.outer(p @ d, d)
        seg = np.linalg.norm(q[1:] - q[:-1], axis=1)
        return seg[on_surface & ~hidden].sum(), seg[on_surface & hidden].sum()

    vis = hid = 0.0
    for i, c in enumerate(centres):
        v, h = add(c, 1.0, d, {i})
        vis, hid = vis + v, hid + h
    r = math.sqrt(1.0 - 0.75 ** 2)
    for i in range(len(centres)):
        for j in range(i + 1, len(centres)):
            e = centres[j] - centres[i]
            if abs(np.linalg.norm(e) - 1.5) > 1e-9:
                continue
            v, h = add(0.5 * (centres[i] + centres[j]), r, e / 1.5, {i, j})
            vis, hid = vis + v, hid + h
    return vis, hid


def print_exact_table(line_rows):
    exact = exact_fused_sphere_lengths(3, VIEW)
    print()
    print("27 fused spheres against the exact spheres (model units, view (1,1,1)):")
    print("| %-30s | %10s | %10s | %10s | %10s |" % ("lines", "visible", "rel diff", "hidden", "rel diff"))
    print("|%s|" % "|".join("-" * w for w in (32, 12, 12, 12, 12)))
    print("| %-30s | %10.4f | %10s | %10.4f | %10s |" % ("exact", exact[0], "", exact[1], ""))
    for name, fc, ours, _ in line_rows:
        if not name.startswith("27 fused spheres"):
            continue
        if "[occ mesh]" not in name:
            f = [fc[(k, "outline")] + fc[(k, "hard")] for k in ("visible", "hidden")]
            print("| %-30s | %10.4f | %+10.4f | %10.4f | %+10.4f |" % (
                "FreeCAD projectEx outline+hard", f[0], f[0] / exact[0] - 1, f[1], f[1] / exact[1] - 1))
        o = [sum(v for (k, _), v in ours.items() if k == kind) for kind in ("visible", "hidden")]
        label = "ours, " + ("OCC's mesh" if "[occ mesh]" in name else "our mesh")
        print("| %-30s | %10.4f | %+10.4f | %10.4f | %+10.4f |" % (
            label, o[0], o[0] / exact[0] - 1, o[1], o[1] / exact[1] - 1))


def print_lines_table(line_rows):
    print()
    print("Same lines? Length in model units, view (1,1,1); FreeCAD: projectEx on the exact B-rep; "
          "ours: hidden-line drawing of our tessellation (chordal 1e-3 of the size)")
    print("| %-22s | %-7s | %-10s | %-12s | %10s | %10s | %9s |" % (
        "shape", "kind", "freecad", "ours", "freecad", "ours", "rel diff"))
    print("|%s|" % "|".join("-" * w for w in (24, 9, 12, 14, 12, 12, 11)))
    for name, fc, ours, scale in line_rows:
        for kind in ("visible", "hidden"):
            used = set()
            for cls in ("outline", "hard", "smooth", "seam"):
                f = fc[(kind, cls)]
                o_cls = OURS_FOR.get(cls)
                o = ours.get((kind, o_cls)) if o_cls else None
                if o_cls:
                    used.add(o_cls)
                if f == 0.0 and not o:
                    continue
                rel = "%9.4f" % ((o - f) / f) if (o is not None and f > 0) else "%9s" % "-"
                print("| %-22s | %-7s | %-10s | %-12s | %10.4f | %10s | %s |" % (
                    name, kind, cls, o_cls or "(none)", f, "%10.4f" % o if o is not None else "-", rel))
            for (k, c), o in sorted(ours.items()):
                if k == kind and c not in used:
                    print("| %-22s | %-7s | %-10s | %-12s | %10s | %10.4f | %9s |" % (name, kind, "(none)", c, "-", o, "-"))
            f_all = sum(v for (k, _), v in fc.items() if k == kind and _ != "iso")
            f_drawn = fc[(kind, "outline")] + fc[(kind, "hard")]
            o_all = sum(v for (k, _), v in ours.items() if k == kind)
            print("| %-22s | %-7s | %-10s | %-12s | %10.4f | %10.4f | %9.4f |" % (
                name, kind, "outl+hard", "all ours", f_drawn, o_all, (o_all - f_drawn) / f_drawn if f_drawn else float("nan")))
            print("| %-22s | %-7s | %-10s | %-12s | %10.4f | %10s | %9s |" % (name, kind, "all (no iso)", "", f_all, "", ""))
        print("|   (our pixel scale %.4f px per model unit)" % scale)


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
    line_cases = []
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
            line_cases.append((name, freecad_lengths(proj), os.path.join(out_dir, ours_case[len("ours:"):] + ".off"), path))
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
    if gestalt is not None:
        line_rows = []
        for name, fc, off, occ_off in line_cases:
            ours, scale = ours_lengths(off, out_dir)
            occ, _ = ours_lengths(occ_off, out_dir)
            line_rows.append((name, fc, ours, scale))
            # Cross-check: our hidden-line drawing of OpenCASCADE's tessellation, to tell the
            # tessellation's share of a difference from the hidden-line algorithm's.
            line_rows.append((name + " [occ mesh]", fc, occ, _))
        print_lines_table(line_rows)
        print_exact_table(line_rows)
    print("Files in", out_dir)


main()
