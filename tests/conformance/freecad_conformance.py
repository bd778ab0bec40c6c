#!/usr/bin/env python3
"""FreeCAD conformance: the same parts built with FreeCAD's Part module (exact B-rep volumes,
freecad_parts.py run by freecadcmd) and with gestalt at chordal tolerance T.

The bound. Each curved operand is tessellated by gestalt within chordal distance T of its exact
surface (the primitives report the bound they achieve: Tessellated.chordal_error <= T). The
region between an exact operand and its tessellation lies within distance T of the curved part
of its surface, so its volume is at most T * area, to first order in T (the shell of a sphere of
radius r has volume T * A * (1 - T / r + ...); for the small holes, r = 0.12, the relative
second-order term is 8% at T = 1e-2, and it makes the shell smaller, not larger). A regularized
boolean's result differs from the exact result at most where an operand differs from its
tessellation (the symmetric difference of the results lies in the union of the operands'), so
    |V_gestalt - V_exact| <= T * (sum of the curved operands' exact areas)
(flat faces and polygonal outlines are exact in both). The table gives the ratio of the
measured difference to that bound; a ratio above 1 fails. Since our spheres and cylinders are
inscribed (vertices on the surface), their difference is one-signed and about T * A / 2.

Usage: freecad_conformance.py WORK_DIR [--doc docs/CONFORMANCE.md]
  Needs the gestalt module on PYTHONPATH. Exit 77 (ctest SKIP_RETURN_CODE) when freecadcmd
  is not installed, saying so.
"""
import json
import math
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import freecad_gear  # noqa: E402  (the same outline and holes as freecad_parts.py)
SKIP = 77
TOLERANCES = (1e-2, 1e-3)
BOUND_SLACK = 1.01  # room for the T^2 term of the shell volume (T / r <= 0.01 for r >= 1 at T = 1e-2)


def freecad_reference(work):
    exe = shutil.which("freecadcmd")
    if not exe:
        return None, "freecadcmd not found (Debian package freecad is not installed)"
    out = os.path.join(work, "freecad_parts.json")
    env = dict(os.environ, GESTALT_FREECAD_OUT=out)
    t = time.time()
    r = subprocess.run([exe, os.path.join(HERE, "freecad_parts.py")], env=env, capture_output=True, text=True, timeout=600)
    if r.returncode != 0 or not os.path.exists(out):
        raise SystemExit("freecadcmd failed: " + (r.stderr or r.stdout)[-2000:])
    return json.load(open(out)), time.time() - t


def build(g, name, T):
    """gestalt's part `name` at chordal tolerance T (a Solid)."""
    tol = g.Tolerance.chordal_only(T)
    X, Y, Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)

    def sphere(r, at=(0, 0, 0)):
        return g.Solid(g.sphere(r, tol).mesh).transformed(g.Transform.translate(at))

    def cylinder(r, h, axis=Z, at=(0, 0, 0)):
        c = g.Solid(g.cylinder(r, h, tol, center=True).mesh)
        if axis == X:
            c = c.transformed(g.Transform.rotate(math.pi / 2, Y))
        elif axis == Y:
            c = c.transformed(g.Transform.rotate(math.pi / 2, X))
        return c.transformed(g.Transform.translate(at))

    def box(size, at=(0, 0, 0)):
        return g.Solid(g.box(size)).transformed(g.Transform.translate(at))

    if name == "sphere - 3 cylinders":
        return sphere(1.0) - cylinder(0.5, 3.0, Z) - cylinder(0.5, 3.0, Y) - cylinder(0.5, 3.0, X)
    if name == "27 fused spheres":
        return g.union_all([sphere(1.0, (1.5 * i, 1.5 * j, 1.5 * k)) for i in range(3) for j in range(3) for k in range(3)])
    if name == "gear with 7 holes":
        gear = g.linear_extrude(g.polygon(freecad_gear.gear_points()), 0.3)
        for x, y, r in freecad_gear.HOLES:
            gear = gear - cylinder(r, 0.5, Z, (x, y, 0.15))
        return gear
    if name == "cubes on an edge":
        return box(1) + box(1, (1, 1, 0))
    if name == "cubes on a vertex":
        return box(1) + box(1, (1, 1, 1))
    if name == "tangent spheres":
        return sphere(1.0) + sphere(1.0, (2, 0, 0))
    if name == "pocket flush with a face":
        return box(1) - box(0.5, (0.25, 0.25, 0.5))
    if name == "torus":
        return g.Solid(g.torus(1.0, 0.25, tol).mesh)
    if name == "revolved ring":
        # rotate_extrude takes OpenSCAD fragments: the fewest segments whose chord is within T
        # of the outer circle (r = 1), as gestalt's own circles choose them.
        n = math.ceil(math.pi / math.acos(1.0 - T))
        return g.rotate_extrude(g.polygon([[0.5, 0], [1, 0], [1, 0.5], [0.5, 0.5]]), fn=n)
    raise KeyError(name)


def check(g, ref, work):
    rows, bad = [], []
    for name, r in ref.items():
        for T in TOLERANCES:
            if name == "27 fused spheres" and T < 1e-2:
                continue  # 93k triangles, ~15 s CPU: bench/ measures it; the suite keeps T = 1e-2
            t = time.time()
            s = build(g, name, T)
            secs = time.time() - t
            ok_solid = g.validate(s.to_mesh()).valid_solid
            diff = s.volume - r["volume"]
            bound = T * r["operand_area"]
            exact = bound == 0.0
            limit = 1e-12 * r["volume"] if exact else BOUND_SLACK * bound
            passed = ok_solid and abs(diff) <= limit
            rows.append(dict(name=name, T=T, exact=r["volume"], ours=s.volume, diff=diff, bound=bound,
                             ratio=(abs(diff) / bound if bound else float("nan")), triangles=s.triangle_count,
                             seconds=secs, valid=ok_solid, passed=passed))
            if not passed:
                bad.append(rows[-1])
    return rows, bad


def table(rows, fc_seconds):
    lines = ["| part | T | FreeCAD volume (exact B-rep) | gestalt volume | difference | bound T*A | ratio | triangles | gestalt s | result |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        ratio = "exact" if r["bound"] == 0 else "%.3f" % r["ratio"]
        bound = "0 (flat)" if r["bound"] == 0 else "%.3e" % r["bound"]
        lines.append("| %s | %g | %.12g | %.12g | %.3e | %s | %s | %d | %.2f | %s |" % (
            r["name"], r["T"], r["exact"], r["ours"], r["diff"], bound, ratio, r["triangles"], r["seconds"],
            "pass" if r["passed"] else ("FAIL (not a valid solid)" if not r["valid"] else "FAIL")))
    return "\n".join(lines) + "\n\nFreeCAD built all parts in %.1f s (freecadcmd, including start-up)." % fc_seconds


def main():
    work = os.path.abspath(sys.argv[1])
    os.makedirs(work, exist_ok=True)
    ref, fc_seconds = freecad_reference(work)
    if ref is None:
        print("SKIPPED:", fc_seconds)
        return SKIP
    import gestalt
    rows, bad = check(gestalt, ref, work)
    text = table(rows, fc_seconds)
    print(text)
    if "--doc" in sys.argv:
        doc = sys.argv[sys.argv.index("--doc") + 1]
        content = open(doc).read()
        begin, end = "<!-- freecad table -->", "<!-- end freecad table -->"
        head, rest = content.split(begin)
        content = head + begin + "\n" + text + "\n" + end + rest.split(end, 1)[1]
        open(doc, "w").write(content)
    for r in bad:
        print("FAIL: %s at T = %g: difference %.3e, bound %.3e, valid %s" % (r["name"], r["T"], r["diff"], r["bound"], r["valid"]))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
