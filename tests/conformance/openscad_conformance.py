#!/usr/bin/env python3
"""OpenSCAD conformance: every 3D example Debian's openscad ships, and our own cases.

For each .scad: `openscad -o x.csg x.scad`, then `openscad -o x.stl x.csg` (the reference is
rendered from the same .csg we read, so both see the same 6-digit numbers the .csg export
writes; binary STL, as the ASCII one has only 6 digits), then `gestalt compare x.csg x.stl`, which reads x.csg with gestalt's reader
(OpenSCAD-compatible tessellation) and compares volume and symmetric Hausdorff distance.
Pass: relative volume difference <= 1e-6 and Hausdorff <= 1e-5 of the bbox diagonal.
OpenSCAD's outputs are cached by a hash of the example's folder contents in the build tree.

Every example must end in the status EXPECTED names ("pass", or a named unsupported
feature); anything else (a failure, a crash, an unexpected error) fails the test.
A known difference from OpenSCAD counts only with its proof: an example in EXPLAINED whose
volume agrees but whose Hausdorff distance does not is "differs from OpenSCAD: ..." when its
checker proves, from the .csg's numbers and both meshes, that the exact result is ours and
that the measured distance is what OpenSCAD's snapping explains; otherwise it is a failure.
Usage: openscad_conformance.py GESTALT_EXE WORK_DIR [--doc docs/CONFORMANCE.md] [--only NAME]
"""
import concurrent.futures
import hashlib
import json
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import example017_slots  # noqa: E402

EXAMPLES = "/usr/share/openscad/examples"
HERE = os.path.dirname(os.path.abspath(__file__))
OPENSCAD_TIMEOUT = 180   # seconds per openscad run (the reference); longer: "reference timed out"
GESTALT_TIMEOUT = 600    # seconds per gestalt run (example024: 40 s CPU; 80-240 s wall when the machine is loaded)
VOLUME_LIMIT = 1e-6
HAUSDORFF_LIMIT = 1e-5

# What each example is expected to give. "pass", the reason it is not in the 3D comparison,
# or a known failure ("fail", or the start of a known error) listed in docs/CONFORMANCE.md.
# A reason is matched against the start of gestalt's error message (after "file:line:col: ").
EXPECTED = {
    "Advanced/GEB": "pass",
    "Advanced/animation": "pass",
    "Advanced/assert": "pass",
    "Advanced/children": "pass",
    "Advanced/children_indexed": "pass",
    "Advanced/module_recursion": "2D design",
    "Advanced/offset": "pass",
    "Advanced/surface_image": "pass",
    "Basics/CSG-modules": "pass",
    "Basics/CSG": "pass",
    "Basics/LetterBlock": "pass",
    "Basics/linear_extrude": "pass",
    "Basics/logo": "pass",
    "Basics/logo_and_text": "pass",
    "Basics/projection": "pass",
    "Basics/rotate_extrude": "pass",
    "Basics/text_on_cube": "pass",
    "Functions/echo": "no geometry",
    "Functions/functions": "pass",
    "Functions/list_comprehensions": "2D design",
    "Functions/polygon_areas": "2D design",
    "Functions/recursion": "2D design",
    "Old/example001": "pass",
    "Old/example002": "pass",
    "Old/example003": "pass",
    "Old/example004": "pass",
    "Old/example005": "pass",
    "Old/example006": "pass",
    "Old/example007": "pass",
    "Old/example008": "pass",
    "Old/example009": "pass",
    "Old/example010": "pass",
    "Old/example011": "pass",
    "Old/example012": "pass",
    "Old/example013": "pass",
    "Old/example014": "pass",
    "Old/example015": "2D design",
    "Old/example016": "pass",
    "Old/example017": "differs from OpenSCAD: its 3D grid moves the slits' ends",
    "Old/example018": "pass",
    "Old/example019": "pass",
    "Old/example020": "pass",
    "Old/example021": "pass",
    "Old/example022": "pass",
    "Old/example023": "pass",
    "Old/example024": "pass",
    "Parametric/candleStand": "pass",
    "Parametric/sign": "pass",
    "gestalt/booleans": "pass",
    "gestalt/dxf_arcs": "pass",
    "gestalt/dxf_blocks": "pass",
    "gestalt/dxf_polylines": "pass",
    "gestalt/extrude_file": "pass",
    "gestalt/extrude_rotate_edges": "pass",
    "gestalt/extrude_scale_zero": "pass",
    "gestalt/extrude_touching": "pass",
    "gestalt/extrude_twist_ties": "pass",
    "gestalt/extrusions": "pass",
    "gestalt/hull_offset": "pass",
    "gestalt/import_amf": "pass",
    "gestalt/leniency_mixed": "pass",
    "gestalt/leniency_nonfinite": "pass",
    "gestalt/leniency_singular": "pass",
    "gestalt/minkowski_both_concave": "pass",
    "gestalt/minkowski_concave_l": "pass",
    "gestalt/minkowski_union_2d": "pass",
    "gestalt/polyhedron_faces": "pass",
    "gestalt/polyhedron_mixed": "pass",
    "gestalt/polyhedron_orientations": "pass",
    "gestalt/primitives": "pass",
    "gestalt/projection_cut": "pass",
    "gestalt/projection_on_plane": "pass",
    "gestalt/projection_shadow": "pass",
    "gestalt/resize_auto": "pass",
    "gestalt/resize_boolean": "pass",
    "gestalt/resize_fixed": "pass",
    "gestalt/surface_dat": "pass",
    "gestalt/surface_difference": "pass",
    "gestalt/surface_png": "pass",
    "gestalt/svg_paths": "pass",
    "gestalt/svg_shapes": "pass",
    "gestalt/svg_units": "pass",
    "gestalt/text_alignment": "pass",
    "gestalt/text_directions": "pass",
    "gestalt/text_fonts": "pass",
}


# Checkers of known differences: (name) -> function(gestalt, csg, stl, work, compare json) -> bool.
def explain_example017(gestalt, csg, stl, work, c):
    off = os.path.join(work, "example017_gestalt.off")
    rc, _, _ = run([gestalt, "convert", csg, off], GESTALT_TIMEOUT)
    lines = []
    ok = rc == 0 and example017_slots.prove(csg, stl, off, c["hausdorff"], lines.append)
    open(os.path.join(work, "example017_proof.txt"), "w").write("\n".join(lines) + "\n")
    return ok


EXPLAINED = {"Old/example017": ("differs from OpenSCAD: its 3D grid moves the slits' ends "
                                "(tests/conformance/example017_slots.py)", explain_example017)}


def examples():
    out = []
    for root, _, files in os.walk(EXAMPLES):
        for f in sorted(files):
            if f.endswith(".scad"):
                out.append((os.path.relpath(os.path.join(root, f), EXAMPLES)[:-5], os.path.join(root, f)))
    for f in sorted(os.listdir(os.path.join(HERE, "cases"))):
        if f.endswith(".scad"):
            out.append(("gestalt/" + f[:-5], os.path.join(HERE, "cases", f)))
    return sorted(out)


def folder_hash(scad):
    h = hashlib.sha256()
    h.update(subprocess.run(["openscad", "--version"], capture_output=True, text=True).stderr.encode() + b"binstl")
    h.update(open(scad, "rb").read())
    folder = os.path.dirname(scad)
    for f in sorted(os.listdir(folder)):
        p = os.path.join(folder, f)
        if os.path.isfile(p) and not f.endswith(".scad") and not f.endswith(".json"):
            h.update(f.encode())
            h.update(open(p, "rb").read())
    return h.hexdigest()[:16]


def run(cmd, timeout, cwd=None):
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, cwd=cwd)
        return r.returncode, r.stdout, r.stderr
    except subprocess.TimeoutExpired:
        return None, "", ""


def reference(name, scad, work):
    """openscad's .csg and .stl for `scad`, cached in work/cache/<hash>/. Returns (dir, status)."""
    d = os.path.join(work, "cache", folder_hash(scad))
    os.makedirs(d, exist_ok=True)
    status_file = os.path.join(d, "status")
    if os.path.exists(status_file):
        return d, open(status_file).read()
    folder = os.path.dirname(scad)
    for f in os.listdir(folder):  # imported files sit next to the .csg, as next to the .scad
        p = os.path.join(folder, f)
        if os.path.isfile(p) and not f.endswith(".scad"):
            shutil.copy(p, d)
    csg, stl = os.path.join(d, "x.csg"), os.path.join(d, "x.stl")
    rc, _, err = run(["openscad", "-o", csg, scad], OPENSCAD_TIMEOUT)
    if rc is None:
        status = "reference timed out (csg)"
    elif rc != 0 or not os.path.exists(csg):
        status = "openscad failed to export .csg"
    else:
        t = time.time()
        rc, _, err = run(["openscad", "--export-format", "binstl", "-o", stl, csg], OPENSCAD_TIMEOUT)
        if rc is None:
            status = "reference timed out (%d s)" % OPENSCAD_TIMEOUT
        elif "Current top level object is not a 3D object" in err or "top level object is not a 3D" in err:
            status = "reference is 2D"
        elif "Current top level object is empty" in err:
            status = "reference is empty"
        elif rc != 0 or not os.path.exists(stl):
            status = "openscad failed to export .stl"
        else:
            status = "ok %.1f" % (time.time() - t)
    if not status.startswith("reference timed out"):  # a timeout is retried next time
        open(status_file, "w").write(status)
    return d, status


def check(gestalt, name, scad, work):
    t0 = time.time()
    d, ref = reference(name, scad, work)
    row = {"name": name, "reference": ref}
    csg, stl = os.path.join(d, "x.csg"), os.path.join(d, "x.stl")
    if not os.path.exists(csg):
        row.update(status="reference: " + ref)
        return row
    t = time.time()
    rc, out, err = run([gestalt, "info", "--json", csg], GESTALT_TIMEOUT)
    msg = err.strip().splitlines()[-1] if err.strip() else ""
    if rc is None:
        row.update(status="gestalt timed out")
    elif rc < 0:
        row.update(status="CRASH (signal %d)" % -rc)
    elif rc != 0:
        # "gestalt: file:line:col: message" -> the message
        m = msg.split(": ", 1)[-1]
        parts = m.split(": ", 1)
        if parts[0].count(":") >= 2 and len(parts) > 1:
            m = parts[1]
        if "is a 2D design" in m:
            m = "2D design"
        row.update(status=m)
    elif ref.startswith("reference is empty") and json.loads(out)["triangles"] == 0:
        row.update(status="no geometry")
    elif not ref.startswith("ok"):
        row.update(status="reference: " + ref)
    else:
        rc, out, err = run([gestalt, "compare", "--json", "--rel-error", "1e-6", csg, stl], GESTALT_TIMEOUT)
        if rc != 0 or not out.strip():
            row.update(status="compare failed: " + (err.strip().splitlines() or ["timeout"])[-1])
        else:
            c = json.loads(out)
            row.update(volume=c["rel_volume_diff"], hausdorff=c["hausdorff_rel"])
            ok = c["rel_volume_diff"] <= VOLUME_LIMIT and c["hausdorff_rel"] <= HAUSDORFF_LIMIT
            row.update(status="pass" if ok else "fail")
            if not ok and name in EXPLAINED and c["rel_volume_diff"] <= VOLUME_LIMIT:
                reason, checker = EXPLAINED[name]
                if checker(gestalt, csg, stl, work, c):
                    row.update(status=reason)
    row["gestalt_s"] = time.time() - t
    row["total_s"] = time.time() - t0
    return row


def verdict(row):
    expected = EXPECTED.get(row["name"], "(not in the table)")
    s = row["status"]
    if s == "pass":
        return "ok" if expected == "pass" else "ok (now passes; update EXPECTED)"
    if expected == "fail" and s == "fail":
        return "ok (known failure)"
    if expected != "pass" and s.startswith(expected):
        return "ok"
    if row.get("reference", "").startswith("reference timed out") or s.startswith("reference timed out"):
        # OpenSCAD itself did not finish in time on this (shared, 2-core) machine: nothing to
        # compare against, which says nothing about gestalt. Reported, not failed.
        return "skipped (reference timed out here)"
    return "REGRESSION (expected %s)" % expected


def table(rows):
    lines = ["| example | result | rel. volume diff | Hausdorff / diagonal | gestalt s |",
             "|---|---|---|---|---|"]
    for r in rows:
        v = "%.2e" % r["volume"] if "volume" in r else ""
        h = "%.2e" % r["hausdorff"] if "hausdorff" in r else ""
        g = "%.2f" % r["gestalt_s"] if "gestalt_s" in r else ""
        lines.append("| %s | %s | %s | %s | %s |" % (r["name"], r["status"], v, h, g))
    return "\n".join(lines)


def main():
    gestalt, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    doc = sys.argv[sys.argv.index("--doc") + 1] if "--doc" in sys.argv else None
    os.makedirs(work, exist_ok=True)
    t0 = time.time()
    items = examples()
    if "--only" in sys.argv:
        items = [e for e in items if e[0] == sys.argv[sys.argv.index("--only") + 1]]
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        rows = list(pool.map(lambda e: check(gestalt, e[0], e[1], work), items))
    bad = []
    for r in rows:
        r["verdict"] = verdict(r)
        if r["verdict"].startswith("REGRESSION"):
            bad.append(r)
    text = table(rows)
    counts = {}
    for r in rows:
        key = r["status"] if r["status"] in ("pass", "fail") else "not compared"
        if r["status"].startswith("differs from OpenSCAD"):
            key = "differ from OpenSCAD (proven)"
        counts[key] = counts.get(key, 0) + 1
    summary = "%d examples: %s; %.0f s" % (len(rows), ", ".join("%d %s" % (v, k) for k, v in sorted(counts.items())),
                                           time.time() - t0)
    print(text)
    print(summary)
    open(os.path.join(work, "conformance.md"), "w").write(text + "\n\n" + summary + "\n")
    if doc and "--only" not in sys.argv:
        content = open(doc).read() if os.path.exists(doc) else ""
        head = content.split("<!-- table -->")[0]
        tail = content.split("<!-- end table -->", 1)[1] if "<!-- end table -->" in content else "\n"
        open(doc, "w").write(head + "<!-- table -->\n" + text + "\n\n" + summary + "\n<!-- end table -->" + tail)
    for r in bad:
        print("%s: %s, %s" % (r["name"], r["status"], r["verdict"]))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
