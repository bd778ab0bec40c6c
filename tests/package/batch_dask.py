#!/usr/bin/env python3
"""200 variants of examples/bracket.py on a local Dask cluster (registered with ctest as batch_dask).

    python3 tests/package/batch_dask.py WORK_DIR

A LocalCluster of 2 workers in this process, on loopback TCP (Debian's python3-distributed),
runs gestalt.batch.run over 200 brackets. Checks: every variant ok and a valid solid, each
volume within the bound of its exact volume (true circles) that the hole tolerance allows, each
STL reads back with the recorded volume, the summary lists 200 rows; a second run resumes all
200 without making any; a table with one impossible variant records its error and makes the
rest. Exit 77 (skipped) without distributed; 0 when every check holds.
"""
import csv
import os
import shutil
import sys

import gestalt

sys.path.insert(0, os.path.join(os.environ["GESTALT_SOURCE_DIR"], "examples"))
import bracket  # noqa: E402

try:
    import distributed
except ImportError:
    print("skipped: no module distributed (Debian: python3-distributed)")
    sys.exit(77)


def main(work):
    shutil.rmtree(work, ignore_errors=True)
    out = os.path.join(work, "brackets")
    rows = bracket.variants(200)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, protocol="tcp://",
                                  host="127.0.0.1", dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:"), cluster.scheduler_address
        summary = gestalt.batch.run(bracket.bracket, rows, out, scheduler=client, progress=False)
        assert summary.made == 200 and summary.ok == 200 and not summary.failed, summary
        worst = 0.0
        for record in summary.records:
            assert record["valid"], record
            exact, bound = bracket.bracket_volume(**record["params"])
            worst = max(worst, abs(record["volume"] - exact) / bound)
            mesh = gestalt.read_mesh(os.path.join(out, record["id"] + ".stl"))
            assert gestalt.validate(mesh).valid_solid, record["id"]
            assert abs(gestalt.info(mesh)["volume"] - record["volume"]) <= 1e-5 * record["volume"], record["id"]
        assert worst <= 1.0, worst
        with open(os.path.join(out, "summary.csv")) as f:
            table = list(csv.DictReader(f))
        assert len(table) == 200 and all(r["status"] == "ok" for r in table)

        again = gestalt.batch.run(bracket.bracket, rows, out, scheduler=client, progress=False)
        assert again.made == 0 and again.resumed == 200, again

        bad = rows[:3] + [{"id": "too_big", "width": 40.0, "hole_d": 99.0}]
        mixed = gestalt.batch.run(bracket.bracket, bad, os.path.join(work, "mixed"), scheduler=client, progress=False)
        assert mixed.ok == 3 and [r["id"] for r in mixed.failed] == ["too_big"], mixed
        assert "ValueError: hole_d = 99.0 does not fit the plates" in mixed.failed[0]["error"], mixed.failed[0]
    print(f"batch_dask: 200 brackets on 2 Dask workers in {summary.seconds:.3g} s, all valid, volume error at most "
          f"{worst:.3f} of its bound; resumed 200 in {again.seconds:.3g} s; a failing variant recorded")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
