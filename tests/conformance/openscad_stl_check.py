#!/usr/bin/env python3
"""Every OpenSCAD example of the conformance suite, as a user exports it to STL.

For each example openscad_conformance.py expects to evaluate (status "pass" or a proven
difference): `openscad -o x.csg x.scad`, then `gestalt convert x.csg x.stl` and
`gestalt check x.stl`, which reads the file back and runs the full validation (closed,
2-manifold, outward, no degenerate or self-intersecting triangle, exact). Pass: the check
exits 0, or the file holds no triangles and convert said every part was thinner than float32.
OpenSCAD's .csg is cached by a hash of the example's folder in WORK_DIR/cache.
Usage: openscad_stl_check.py GESTALT_EXE WORK_DIR [--only NAME]
"""
import concurrent.futures
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import openscad_conformance as conf  # noqa: E402


def csg_of(scad, work):
    d = os.path.join(work, "cache", conf.folder_hash(scad))
    os.makedirs(d, exist_ok=True)
    csg = os.path.join(d, "x.csg")
    if not os.path.exists(csg):
        folder = os.path.dirname(scad)
        for f in os.listdir(folder):  # imported files sit next to the .csg, as next to the .scad
            p = os.path.join(folder, f)
            if os.path.isfile(p) and not f.endswith(".scad"):
                shutil.copy(p, d)
        rc, _, _ = conf.run(["openscad", "-o", csg, scad], conf.OPENSCAD_TIMEOUT)
        if rc != 0 and os.path.exists(csg):
            os.remove(csg)
    return d, csg


def check(gestalt, name, scad, work):
    t = time.time()
    d, csg = csg_of(scad, work)
    if not os.path.exists(csg):
        return name, "FAIL: openscad did not export .csg", time.time() - t
    stl = os.path.join(d, "gestalt.stl")
    rc, _, err = conf.run([gestalt, "convert", csg, stl], conf.GESTALT_TIMEOUT)
    if rc != 0:
        return name, "FAIL: convert: " + (err.strip().splitlines() or ["timeout"])[-1], time.time() - t
    rc, out, _ = conf.run([gestalt, "check", stl], conf.GESTALT_TIMEOUT)
    if rc == 0:
        return name, "valid", time.time() - t
    if "every part is thinner" in err and "has no triangles" in out:
        return name, "empty (thinner than float32)", time.time() - t
    return name, "FAIL: " + " | ".join(out.strip().splitlines()[:3]), time.time() - t


def main():
    gestalt, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    os.makedirs(work, exist_ok=True)
    items = [e for e in conf.examples()
             if conf.EXPECTED.get(e[0], "").startswith(("pass", "differs from OpenSCAD"))]
    if "--only" in sys.argv:
        items = [e for e in items if e[0] == sys.argv[sys.argv.index("--only") + 1]]
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        rows = list(pool.map(lambda e: check(gestalt, e[0], e[1], work), items))
    for name, status, seconds in rows:
        print("%-28s %-40s %6.2f s" % (name, status, seconds))
    bad = [r for r in rows if r[1].startswith("FAIL")]
    print("%d examples, %d valid STL, %d failed" % (len(rows), len(rows) - len(bad), len(bad)))
    return 1 if bad or not rows else 0


if __name__ == "__main__":
    sys.exit(main())
