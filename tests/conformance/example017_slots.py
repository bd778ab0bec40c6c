#!/usr/bin/env python3
"""Why gestalt and OpenSCAD differ on example017, proven from the .csg's numbers.

The outer disc has slots (square([6, 15], center) at (0, 88.5)), three of them rotated by the
.csg's matrices [[-0.5, -+0.866025], [+-0.866025, -0.5]]; the tripods' tabs (polygon corners
u = 6, 21 at v = 0..6, extruded 6 centred, mapped by [[0, 0, -1], [-1, 0, 0], [0, 1, 0]] and
translated by 102) are rotated by the same matrices. In exact arithmetic on those numbers each
tab's faces coincide with its slot's walls (checked below with rationals), so the regularized
union fills the slots and has no faces inside them.

Both programs first snap the disc's 2D difference to the 2^-16 grid (truncating toward zero),
which moves the rotated slot corners by up to 1.5e-5 while the 3D tabs stay where the matrices
put them: each slot wall then leaves a slit (a gap of 1e-6..2e-5) along the part where the
snapped wall lies outside the tab face. The slit ends where the snapped wall crosses the tab
face; the wall and the face are 4e-7 radians apart, so that crossing moves by
15 / (gap difference) ~ 2.5e6 times any displacement of the tab. gestalt keeps the tab exact:
its slit ends must be the exact crossings (up to its tab's 1e-14: the matrices are
composed in doubles). OpenSCAD 2021.01 also snaps 3D
vertices (its 2^-20 grid, up to sqrt(3) * 2^-21 = 8.3e-7 per vertex): its slit ends must lie
where the exact gap is within that of zero, and the two meshes then differ by at most the
distance between corresponding slit ends (the Hausdorff distance compare measures).

Usage: example017_slots.py X.CSG OPENSCAD.STL GESTALT.OFF [HAUSDORFF]; exit 0 when every
check holds (then a Hausdorff distance up to the printed bound is explained), 1 otherwise.
"""
import math
import struct
import sys
from fractions import Fraction as F

GRID_2D = 2 ** 16            # OpenSCAD's CLIPPER_SCALE (gestalt's Grid2d)
GRID_3D_MOVE = math.sqrt(3) * 2.0 ** -21   # the farthest a vertex moves onto OpenSCAD's 2^-20 grid
ROTATIONS = {"120": ("-0.5", "-0.866025", "0.866025", "-0.5"), "240": ("-0.5", "0.866025", "-0.866025", "-0.5")}
CSG_TEXT = ["[[-0.5, -0.866025, 0, 0], [0.866025, -0.5, 0, 0]", "[[-0.5, 0.866025, 0, 0], [-0.866025, -0.5, 0, 0]",
            "[0, 1, 0, 88.5]", "square(size = [6, 15], center = true)", "[0, 1, 0, 102]",
            "[[0, 0, -1, 0], [-1, 0, 0, 0], [0, 1, 0, 0]", "[6, 6], [6, 0], [21, 0], [21, 6]",
            "linear_extrude(height = 6, center = true", "[0, 1, 0, 36]", "square(size = [6, 10], center = true)",
            "[71, 74], [71, 80], [61, 80], [61, 74]", "[0, 0, 1, 74]"]
# The slots, in the slot's frame (before the rotation): walls x = +-3 and y = centre +- half
# length; the tab filling each (u = 102 - y) and the height of the disc's bottom face.
SLOTS = {"outer": (F(177, 2), F(15, 2), 0.0), "inner": (F(36), F(5), 74.0)}


def rotate_exact(r, x, y):
    a, b, c, d = (F(float(s)) for s in r)  # the double nearest each .csg number, exactly
    return a * x + b * y, c * x + d * y


def tab_corners(r, centre, half):
    """The tab (u in [102 - centre - half, 102 - centre + half] from the tripod's polygon, w in
    [-3, 3] from the centred extrusion of 6) through [[0,0,-1],[-1,0,0],[0,1,0]]:
    (x, y) = (-w, -u); + (0, 102); then the rotation: its corners in xy, exactly."""
    return {rotate_exact(r, -F(w), 102 - u) for u in (102 - centre - half, 102 - centre + half) for w in (-3, 3)}


def slot_corners(r, centre, half):
    """square([6, 2 half], center = true) + (0, centre), rotated: its corners, exactly."""
    return {rotate_exact(r, F(x), centre + s * half) for x in (-3, 3) for s in (-1, 1)}


def slot_corner_snapped(r, x, y):
    """As both programs compute it: the rotation in doubles, then truncation onto 2^-16."""
    a, b, c, d = (float(s) for s in r)
    return tuple(F(math.trunc(v * GRID_2D), GRID_2D) for v in (a * x + b * y, c * x + d * y))


def gap(p, q0, q1, centre):
    """Signed distance of p from the line q0 q1, positive away from `centre` (a slit)."""
    dx, dy = q1[0] - q0[0], q1[1] - q0[1]
    s = lambda z: (z[0] - q0[0]) * dy - (z[1] - q0[1]) * dx
    sign = -1 if s(centre) > 0 else 1
    return float(s(p) * sign) / math.hypot(float(dx), float(dy))


def read_stl_vertices(path):
    data = open(path, "rb").read()
    n = struct.unpack("<I", data[80:84])[0]
    out = set()
    for i in range(n):
        f = struct.unpack("<12f", data[84 + 50 * i:84 + 50 * i + 48])
        out.update((f[3:6], f[6:9], f[9:12]))
    return out


def read_off_vertices(path):
    words = open(path).read().split()
    nv = int(words[1])
    return {tuple(float(w) for w in words[4 + 3 * i:7 + 3 * i]) for i in range(nv)}


def on_wall(vertices, p0, p1, z, tolerance):
    """Parameters t in (0, 1) of the vertices at height z within `tolerance` of segment p0 p1."""
    (x0, y0), (x1, y1) = (tuple(float(c) for c in p) for p in (p0, p1))
    length = math.hypot(x1 - x0, y1 - y0)
    ts = []
    for v in vertices:
        if v[2] != z:
            continue
        t = ((v[0] - x0) * (x1 - x0) + (v[1] - y0) * (y1 - y0)) / length ** 2
        off = abs((v[0] - x0) * (y1 - y0) - (v[1] - y0) * (x1 - x0)) / length
        if 1e-4 < t < 1 - 1e-4 and off < tolerance:
            ts.append(t)
    return sorted(ts)


def prove(csg, stl, off, hausdorff=None, out=print):
    ok = True
    text = open(csg).read()
    for s in CSG_TEXT:
        if s not in text:
            out("the .csg does not contain %r: not the configuration this proof is about" % s)
            return False
    openscad, ours = read_stl_vertices(stl), read_off_vertices(off)
    worst = 0.0
    for (slot, (centre, half, z)), (name, r) in ((a, b) for a in SLOTS.items() for b in ROTATIONS.items()):
        if tab_corners(r, centre, half) != slot_corners(r, centre, half):
            out("%s slot %s: the tab's corners are not the slot's in exact arithmetic" % (slot, name))
            ok = False
        lo, hi = centre - half, centre + half
        walls = {"side x=-3": ((-3, lo), (-3, hi)), "side x=+3": ((3, lo), (3, hi)),
                 "end y=%s" % lo: ((-3, lo), (3, lo)), "end y=%s" % hi: ((-3, hi), (3, hi))}
        for wall, (c0, c1) in walls.items():
            tabs = [rotate_exact(r, *c) for c in (c0, c1)]  # (= the tab's corners, checked above)
            snapped = [slot_corner_snapped(r, *c) for c in (c0, c1)]
            g0, g1 = (gap(p, tabs[0], tabs[1], rotate_exact(r, 0, centre)) for p in snapped)
            length = float(2 * half) if wall.startswith("side") else 6.0
            line = "%s slot %s, %s: snapped wall %+.2e .. %+.2e outside the tab face" % (slot, name, wall, g0, g1)
            exact_t = g0 / (g0 - g1) if (g0 > 0) != (g1 > 0) else None
            ours_t = on_wall(ours, snapped[0], snapped[1], z, 1e-9)
            os_t = on_wall(openscad, snapped[0], snapped[1], z, 2e-5)
            if exact_t is None:
                line += "; no crossing (a slit along all of it)" if g0 > 0 else "; no crossing (no slit)"
                if ours_t:
                    out(line + "; but gestalt has vertices on it at %s" % ours_t)
                    ok = False
                    continue
            else:
                line += "; exact slit end at %.4f" % (exact_t * length)
                # gestalt's tab: the matrices composed in doubles (translation 1e-14 off)
                reach = 1e-13 / abs(g1 - g0)
                if len(ours_t) != 1 or abs(ours_t[0] - exact_t) > reach:
                    out(line + "; gestalt's vertices on it: %s" % [t * length for t in ours_t])
                    ok = False
                    continue
                line += " = gestalt's (%.1e apart; a 1e-13 shift of the tab moves it %.1e)" % (
                    abs(ours_t[0] - exact_t) * length, reach * length)
            for t in os_t:
                # OpenSCAD's slit end: the exact gap there must be within its grid's reach of 0
                g = g0 + t * (g1 - g0)
                shift = abs(t - exact_t) * length if exact_t is not None else min(t, 1 - t) * length
                worst = max(worst, shift)
                line += "; OpenSCAD's at %.4f (exact gap there %.1e %s %.1e)" % (
                    t * length, abs(g), "<=" if abs(g) <= GRID_3D_MOVE else ">", GRID_3D_MOVE)
                if abs(g) > GRID_3D_MOVE:
                    ok = False
            if exact_t is not None and not os_t:
                worst = max(worst, min(exact_t, 1 - exact_t) * length)
                line += "; OpenSCAD has no slit end on it"
            out(line)
    out("exact arithmetic on the .csg's numbers: every tab face coincides with its slot wall (no faces "
        "inside the slots); with the 2D grid both programs use, gestalt's slit ends are the exact ones")
    out("the meshes differ by at most the largest slit-end shift: %.4f" % worst)
    if hausdorff is not None:
        explained = hausdorff <= worst + 1e-4
        out("measured Hausdorff %.4f %s %.4f" % (hausdorff, "<=" if explained else ">", worst + 1e-4))
        ok = ok and explained
    return ok


if __name__ == "__main__":
    h = float(sys.argv[4]) if len(sys.argv) > 4 else None
    sys.exit(0 if prove(sys.argv[1], sys.argv[2], sys.argv[3], h) else 1)
