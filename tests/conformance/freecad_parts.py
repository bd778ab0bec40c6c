"""The FreeCAD conformance parts built with FreeCAD's Part module (OpenCASCADE, exact B-rep).

Run by freecad_conformance.py with FreeCAD's interpreter: `freecadcmd freecad_parts.py`
(freecadcmd takes no script arguments: the output path comes in GESTALT_FREECAD_OUT). Writes
JSON {part: {"volume": V, "operand_area": A}}: V the B-rep volume of the result, A the sum
of the exact surface areas of the curved operands (what the tessellation bound needs).
The same parts, with the same dimensions, are built by freecad_conformance.py with gestalt.
"""
import json
import math
import os

import sys

import FreeCAD
import Part

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import freecad_gear  # noqa: E402  (the outline gestalt builds too)

V = FreeCAD.Vector


def fuse_all(shapes):
    out = shapes[0]
    return out.fuse(shapes[1:]).removeSplitter() if len(shapes) > 1 else out


def curved_area(shapes):
    return sum(s.Area for s in shapes)


def sphere_minus_cylinders():
    sphere = Part.makeSphere(1.0)
    cyls = [Part.makeCylinder(0.5, 3.0, V(0, 0, -1.5), V(0, 0, 1)),
            Part.makeCylinder(0.5, 3.0, V(0, -1.5, 0), V(0, 1, 0)),
            Part.makeCylinder(0.5, 3.0, V(-1.5, 0, 0), V(1, 0, 0))]
    return sphere.cut(cyls), curved_area([sphere] + cyls)


def spheres_27():
    spheres = [Part.makeSphere(1.0, V(1.5 * i, 1.5 * j, 1.5 * k)) for i in range(3) for j in range(3) for k in range(3)]
    return fuse_all(spheres), curved_area(spheres)


def gear_with_holes():
    pts = [V(x, y, 0) for x, y in freecad_gear.gear_points()]
    face = Part.Face(Part.makePolygon(pts + [pts[0]]))
    gear = face.extrude(V(0, 0, 0.3))
    holes = [Part.makeCylinder(r, 0.5, V(x, y, -0.1), V(0, 0, 1)) for x, y, r in freecad_gear.HOLES]
    return gear.cut(holes), curved_area(holes)


def cubes_on_an_edge():
    return Part.makeBox(1, 1, 1).fuse(Part.makeBox(1, 1, 1, V(1, 1, 0))), 0.0


def cubes_on_a_vertex():
    return Part.makeBox(1, 1, 1).fuse(Part.makeBox(1, 1, 1, V(1, 1, 1))), 0.0


def tangent_spheres():
    a, b = Part.makeSphere(1.0), Part.makeSphere(1.0, V(2, 0, 0))
    return a.fuse(b), curved_area([a, b])


def pocket_flush_with_a_face():
    return Part.makeBox(1, 1, 1).cut(Part.makeBox(0.5, 0.5, 0.5, V(0.25, 0.25, 0.5))), 0.0


def torus():
    t = Part.makeTorus(1.0, 0.25)
    return t, t.Area


def revolved_ring():
    """The rectangle [0.5, 1] x [0, 0.5] in the xz plane revolved about z: a thick ring."""
    pts = [V(0.5, 0, 0), V(1, 0, 0), V(1, 0, 0.5), V(0.5, 0, 0.5)]
    ring = Part.Face(Part.makePolygon(pts + [pts[0]])).revolve(V(0, 0, 0), V(0, 0, 1), 360)
    return ring, ring.Area


PARTS = {
    "sphere - 3 cylinders": sphere_minus_cylinders,
    "27 fused spheres": spheres_27,
    "gear with 7 holes": gear_with_holes,
    "cubes on an edge": cubes_on_an_edge,
    "cubes on a vertex": cubes_on_a_vertex,
    "tangent spheres": tangent_spheres,
    "pocket flush with a face": pocket_flush_with_a_face,
    "torus": torus,
    "revolved ring": revolved_ring,
}

out = {}
for name, build in PARTS.items():
    shape, area = build()
    out[name] = {"volume": shape.Volume, "operand_area": area, "valid": shape.isValid(), "solids": len(shape.Solids)}
with open(os.environ["GESTALT_FREECAD_OUT"], "w") as f:
    json.dump(out, f, indent=1)
