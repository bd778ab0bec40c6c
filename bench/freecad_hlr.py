"""FreeCAD's hidden-line projection (TechDraw.projectEx: OpenCASCADE HLRBRep on the exact B-rep)
beside ours (gestalt.render, hidden-dashed SVG, on the same shape tessellated by OpenCASCADE to
1e-3 of its bounding-box diagonal), from view (1, 1, 1), in one run.

Run with FreeCAD's interpreter and the gestalt module on the path:
  PYTHONPATH=build/python freecadcmd bench/freecad_hlr.py
Environment: GESTALT_HLR_RUNS (best of, default 3), GESTALT_HLR_125=1 adds the 125-sphere union.
Our time includes framing, edge extraction, hidden-line removal and writing the SVG; FreeCAD's
only the projection (no SVG).
"""
import os
import sys
import tempfile
import time

import FreeCAD
import Part
import TechDraw

import gestalt

V = FreeCAD.Vector
RUNS = int(os.environ.get("GESTALT_HLR_RUNS", "3"))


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


def edge_length(compound):
    return sum(e.Length for e in compound.Edges) if compound is not None and not compound.isNull() else 0.0


def main():
    cases = [("sphere - 3 cylinders", sphere_minus_cylinders), ("27 fused spheres", lambda: fused_spheres(3))]
    if os.environ.get("GESTALT_HLR_125") == "1":
        cases.append(("125 fused spheres", lambda: fused_spheres(5)))
    out_dir = tempfile.mkdtemp(prefix="freecad_hlr_")
    print("FreeCAD %s, view (1,1,1), best of %d" % (".".join(FreeCAD.Version()[:3]), RUNS))
    print("| %-22s | %9s | %12s | %9s | %10s | %8s | %13s | %13s |" % (
        "shape", "build_s", "freecad_hlr_s", "fc_vis_len", "triangles", "ours_s", "tessellate_s", "ratio fc/ours"))
    print("|%s|" % "|".join("-" * w for w in (24, 11, 14, 11, 12, 10, 15, 15)))
    for name, build in cases:
        t0 = time.perf_counter()
        shape = build()
        build_s = time.perf_counter() - t0
        fc_s, proj = best(lambda: TechDraw.projectEx(shape, V(1, 1, 1)))
        visible = edge_length(proj[0]) + edge_length(proj[1]) + edge_length(proj[3])  # sharp, smooth, outline
        tol = 1e-3 * shape.BoundBox.DiagonalLength
        t0 = time.perf_counter()
        points, facets = shape.tessellate(tol)
        tess_s = time.perf_counter() - t0
        mesh = gestalt.Mesh([(p.x, p.y, p.z) for p in points], [tuple(f) for f in facets])
        path = os.path.join(out_dir, name.replace(" ", "_") + ".svg")
        ours_s, _ = best(lambda: gestalt.render(mesh, path, view="1,1,1", style="hidden-dashed", size=(1000, 1000)))
        print("| %-22s | %9.3f | %12.4f | %9.3f | %10d | %8.4f | %13.3f | %13.2f |" % (
            name, build_s, fc_s, visible, len(facets), ours_s, tess_s, fc_s / ours_s))
    print("SVGs in", out_dir)


main()
