"""`gestalt render` draws every example's mesh in every style, and the pictures agree.

Run by ctest after the examples (fixture examples_out): every mesh the examples wrote
(GESTALT_EXAMPLES_OUT, *.stl) is drawn by the command in the four styles, then
  - each SVG is well-formed XML of the asked size, the line styles have visible lines, painter
    has polygons, hidden-dashed has at least the visible lines of hidden-line plus hidden ones;
  - the shaded picture (z-buffer) colours no pixel that painter's leaves white, within one pixel
    (>= 99.5% of its pixels), and covers >= 90% of painter's (the headlight is a point light at
    the eye, so on the subdivision cage's big flat faces the specular highlight saturates to the
    background's white over 6% of the shape; painter's flat shading stays below 200);
  - the hidden-line picture draws the shape's outline: of the pixels on the border of painter's
    coverage, >= 97% have ink within two pixels, and >= 99% of the ink lies within two pixels of
    the coverage (no lines where there is no shape).
"""
import glob
import os
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import gestalt

EXE = os.environ.get("GESTALT_EXE", "build/tools/gestalt")
OUT = os.environ.get("GESTALT_EXAMPLES_OUT", "build/out")
W, H = 400, 300
MESHES = sorted(glob.glob(os.path.join(OUT, "*.stl")) + glob.glob(os.path.join(OUT, "python", "*.stl")))


def render(mesh, path, style):
    r = subprocess.run([EXE, "render", mesh, "-o", str(path), "--style", style, "--view", "iso",
                        "--size", "%dx%d" % (W, H)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert os.path.getsize(path) > 0


def svg_counts(path):
    root = ET.parse(path).getroot()  # raises on malformed XML
    assert root.tag.endswith("svg") and root.get("width") == str(W) and root.get("height") == str(H)
    counts = {"visible": 0, "hidden": 0, "polygon": 0}
    for el in root.iter():
        cls = el.get("class", "")
        if el.tag.endswith("path"):
            counts[cls.split()[0]] += el.get("d", "").count("M")
        elif el.tag.endswith("polygon"):
            counts["polygon"] += 1
    return counts


def coverage(rgba):
    """Pixels that differ from the white background."""
    return rgba[..., :3].min(axis=2) < 250


def dilate(mask, r):
    out = mask.copy()
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            out |= np.roll(np.roll(mask, dy, axis=0), dx, axis=1)
    return out


def border(mask):
    inner = mask.copy()
    for dy, dx in ((1, 0), (-1, 0), (0, 1), (0, -1)):
        inner &= np.roll(np.roll(mask, dy, axis=0), dx, axis=1)
    return mask & ~inner


def test_examples_were_found():
    assert len(MESHES) >= 6, "examples wrote too few meshes into %s: %s" % (OUT, MESHES)


@pytest.mark.parametrize("mesh", MESHES, ids=[os.path.relpath(m, OUT) for m in MESHES])
def test_every_style_draws_the_example(mesh, tmp_path):
    paths = {}
    for style, ext in (("hidden-line", "svg"), ("hidden-dashed", "svg"), ("painter", "svg"),
                       ("hidden-line", "png"), ("painter", "png"), ("shaded", "png")):
        paths[style, ext] = tmp_path / ("%s.%s" % (style, ext))
        render(mesh, paths[style, ext], style)

    line = svg_counts(paths["hidden-line", "svg"])
    dashed = svg_counts(paths["hidden-dashed", "svg"])
    painter = svg_counts(paths["painter", "svg"])
    assert line["visible"] > 0 and line["hidden"] == 0
    assert dashed["visible"] == line["visible"]
    assert painter["polygon"] > 0

    shaded = coverage(gestalt.read_png(paths["shaded", "png"]))
    painted = coverage(gestalt.read_png(paths["painter", "png"]))
    ink = coverage(gestalt.read_png(paths["hidden-line", "png"]))
    assert painted.sum() > 500, "painter's picture is (nearly) empty"
    inside = (shaded & dilate(painted, 1)).sum() / shaded.sum()
    assert inside >= 0.995, "%.4f of the shaded pixels lie where painter's draws nothing" % inside
    covered = (painted & dilate(shaded, 1)).sum() / painted.sum()
    assert covered >= 0.90, "the shaded picture covers %.4f of painter's pixels" % covered
    outline = border(painted)
    drawn = (outline & dilate(ink, 2)).sum() / outline.sum()
    assert drawn >= 0.97, "the outline is drawn on %.4f of its pixels" % drawn
    stray = (ink & ~dilate(painted, 2)).sum() / ink.sum()
    assert stray <= 0.01, "%.4f of the ink lies off the shape" % stray
