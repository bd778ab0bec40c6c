#!/usr/bin/env python3
"""Agreement rate with OpenSCAD on a corpus of .scad models (the figure issue 12 tracks).

For every .scad under the given folders: OpenSCAD exports x.csg and renders x.stl from it
(openscad_conformance.reference, cached); a model counts when OpenSCAD's STL is a closed
2-manifold with volume (`gestalt info --json` on it). It agrees when gestalt reads x.csg
without an error and its volume is within REL (default 1e-5, relative) of OpenSCAD's.
Prints one line per model and the rate; --json FILE writes the rows.
Usage: corpus_agreement.py GESTALT_EXE WORK_DIR FOLDER... [--rel 1e-5] [--json FILE]
"""
import concurrent.futures
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from openscad_conformance import GESTALT_TIMEOUT, reference, run  # noqa: E402


def models(folders):
    out = []
    for folder in folders:
        for root, _, files in os.walk(folder):
            for f in sorted(files):
                if f.endswith(".scad"):
                    p = os.path.join(root, f)
                    out.append((os.path.relpath(p, os.path.dirname(os.path.abspath(folder)))[:-5], p))
    return sorted(out)


def info(gestalt, path):
    rc, out, err = run([gestalt, "info", "--json", path], GESTALT_TIMEOUT)
    if rc is None:
        return None, "timed out"
    if rc != 0:
        return None, (err.strip().splitlines() or ["exit %s" % rc])[-1]
    return json.loads(out), ""


def check(gestalt, work, name, scad, rel):
    d, status = reference(name, scad, work)
    row = {"name": name, "reference": status}
    if not status.startswith("ok"):
        row["counted"] = False
        return row
    ref, _ = info(gestalt, os.path.join(d, "x.stl"))
    row["counted"] = bool(ref and ref["closed"] and ref["manifold"] and abs(ref["volume"]) > 0)
    if not row["counted"]:
        return row
    ours, err = info(gestalt, os.path.join(d, "x.csg"))
    row["openscad_volume"] = abs(ref["volume"])
    if ours is None:
        row.update(agree=False, error=err)
        return row
    diff = abs(abs(ours["volume"]) - abs(ref["volume"])) / abs(ref["volume"])
    row.update(volume=ours["volume"], rel_diff=diff, closed=ours["closed"] and ours["manifold"],
               agree=diff <= rel and ours["closed"] and ours["manifold"])
    return row


def main():
    args = [a for a in sys.argv[1:]]
    rel = 1e-5
    out_json = None
    if "--rel" in args:
        i = args.index("--rel")
        rel = float(args[i + 1])
        del args[i:i + 2]
    if "--json" in args:
        i = args.index("--json")
        out_json = args[i + 1]
        del args[i:i + 2]
    gestalt, work, folders = os.path.abspath(args[0]), os.path.abspath(args[1]), args[2:]
    os.makedirs(work, exist_ok=True)
    items = models(folders)
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        rows = list(pool.map(lambda e: check(gestalt, work, e[0], e[1], rel), items))
    counted = [r for r in rows if r["counted"]]
    agree = [r for r in counted if r.get("agree")]
    for r in rows:
        if not r["counted"]:
            state = "not counted (%s)" % r["reference"]
        elif r.get("agree"):
            state = "agrees (%.1e)" % r["rel_diff"]
        elif "error" in r:
            state = "DISAGREES: " + r["error"]
        else:
            state = "DISAGREES: volume %.9g vs %.9g (%.1e)%s" % (
                r["volume"], r["openscad_volume"], r["rel_diff"], "" if r["closed"] else ", not closed")
        print("%-50s %s" % (r["name"], state))
    print("%d of %d models OpenSCAD renders closed agree on volume to %g (%.0f%%); %d not counted" % (
        len(agree), len(counted), rel, 100.0 * len(agree) / max(1, len(counted)), len(rows) - len(counted)))
    if out_json:
        json.dump(rows, open(out_json, "w"), indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
