#!/usr/bin/env python3
"""Parts per second of gestalt.batch against workers, beside a plain loop (docs/BENCHMARKS.md).

    PYTHONPATH=build/python python3 bench/batch_bench.py [--variants N] [--workers 1,2] [--out DIR]

N brackets of examples/bracket.py (STL and check record each) made by: a plain Python loop
calling bracket() and writing the STL (no gestalt.batch), gestalt.batch with workers=0 (its own
loop), the local process pool with W processes, and Dask distributed on a LocalCluster of W
worker processes (threads_per_worker=1). Each run starts in an empty folder, so nothing is
resumed; pool and cluster start-up are inside the timing. Prints one row per executor.
"""
import argparse
import os
import shutil
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples"))
import bracket  # noqa: E402

import gestalt  # noqa: E402
import gestalt.batch  # noqa: E402


def timed(name, out, run):
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    start = time.perf_counter()
    made = run(out)
    seconds = time.perf_counter() - start
    print(f"{name:<28} {made:>5} parts {seconds:8.2f} s {made / seconds:8.2f} parts/s", flush=True)


def plain_loop(rows):
    def run(out):
        for row in rows:
            params = {k: v for k, v in row.items() if k != "id"}
            gestalt.write_mesh(gestalt.Solid(bracket.bracket(**params)).to_mesh(), os.path.join(out, row["id"] + ".stl"))
        return len(rows)
    return run


def batch(rows, **kwargs):
    def run(out):
        summary = gestalt.batch.run(bracket.bracket, rows, out, progress=False, **kwargs)
        assert summary.ok == len(rows), summary
        return summary.made
    return run


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variants", type=int, default=100)
    parser.add_argument("--workers", default="1,2")
    parser.add_argument("--out", default="out/batch_bench")
    args = parser.parse_args()
    rows = bracket.variants(args.variants)
    print(f"{args.variants} brackets, load average {os.getloadavg()[0]:.1f} at start, {os.cpu_count()} CPUs")
    timed("plain loop", args.out, plain_loop(rows))
    timed("batch, workers=0 (loop)", args.out, batch(rows, workers=0))
    counts = [int(w) for w in args.workers.split(",")]
    for w in counts:
        timed(f"batch, process pool x{w}", args.out, batch(rows, workers=w))
    try:
        import distributed
    except ImportError:
        print("Dask distributed not installed (Debian: python3-distributed): skipped")
        return 0
    for w in counts:
        with distributed.LocalCluster(n_workers=w, threads_per_worker=1, processes=True, dashboard_address=None,
                                      silence_logs=40) as cluster, distributed.Client(cluster) as client:
            timed(f"batch, Dask x{w} processes", args.out, batch(rows, scheduler=client))
    return 0


if __name__ == "__main__":
    sys.exit(main())
