"""The gear outline and holes of the FreeCAD conformance suite, shared by freecad_parts.py
(FreeCAD) and freecad_conformance.py (gestalt) so both build the same part."""
import math


def gear_points(teeth=24, r_root=1.0, r_tip=1.15):
    """A straight-sided gear outline: per tooth, root, flank, tip, flank (4 corners)."""
    pts = []
    step = 2 * math.pi / teeth
    for t in range(teeth):
        for frac, r in ((0.0, r_root), (0.25, r_tip), (0.5, r_tip), (0.75, r_root)):
            a = step * (t + frac)
            pts.append((r * math.cos(a), r * math.sin(a)))
    return pts


# (x, y, r): a centre hole and six around it.
HOLES = [(0.0, 0.0, 0.25)] + [(0.6 * math.cos(2 * math.pi * k / 6), 0.6 * math.sin(2 * math.pi * k / 6), 0.12)
                              for k in range(6)]
