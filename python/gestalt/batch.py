"""Batch part generation: a part function mapped over a table of parameters.

    import gestalt.batch

    def bracket(width, hole_d):          # at module level (workers import it), returns a solid
        ...

    summary = gestalt.batch.run(bracket, "variants.csv", "out")                 # local processes
    summary = gestalt.batch.run(bracket, rows, "out", scheduler="tcp://host:8786")  # Dask

Each variant (one row: the part function's keyword arguments) is made on a worker, which
returns the files' bytes and a record; this process writes them into the output folder, so
workers need no shared file system: ``<id>.<format>`` for each format, ``<id>.png`` (a shaded
picture, ``picture="png"``) or ``<id>.svg`` (hidden lines), and ``<id>.json`` (the record:
parameters, status, check result, triangles, volume, seconds, the error of a failed variant),
written last. ``summary.csv`` and ``summary.json`` list every variant. A failing variant is
recorded with its error and the rest go on. Run again on the same folder, variants whose record
says ok for the same parameters (and whose files are there) are not redone; failed ones are.

Executors: ``workers=0`` runs a plain loop in this process; by default a local process pool
(``workers`` processes, default the CPU count; the part function must be importable: defined at
module level, the script guarded by ``if __name__ == "__main__":``); ``scheduler`` (an address
or a ``distributed.Client``) runs on Dask distributed, which ships the function by value.
Progress: a line on stderr when it is a terminal, or ``progress=`` a callable
``f(done, total, record)`` or a tqdm-like object (its ``update(1)`` per variant); ``False``: none.
Ctrl-C stops the batch: finished variants stay written, and a rerun resumes.
"""
from __future__ import annotations

import csv
import json
import os
import re
import sys
import tempfile
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import gestalt

Row = Dict[str, Any]
Record = Dict[str, Any]
_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")


@dataclass
class Summary:
    """What run() did: one record per variant (in table order) and the counts."""

    records: List[Record]
    made: int = 0      # variants made in this run (ok or failed)
    resumed: int = 0   # variants found finished in the folder and not redone
    seconds: float = 0.0
    failed: List[Record] = field(default_factory=list)

    @property
    def ok(self) -> int:
        return sum(1 for r in self.records if r["status"] == "ok")

    def __repr__(self) -> str:
        return (f"<gestalt.batch.Summary {len(self.records)} variants: {self.ok} ok, {len(self.failed)} failed, "
                f"{self.resumed} resumed, {self.seconds:.3g} s>")


def _number(text: str) -> Any:
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def read_table(source: Union[str, os.PathLike, Iterable[Mapping[str, Any]]]) -> List[Row]:
    """The rows of a parameter table: a .csv file (a header line; numbers become int or float),
    a .json file (a list of objects) or an iterable of mappings."""
    if isinstance(source, (str, os.PathLike)):
        path = os.fspath(source)
        if path.lower().endswith(".csv"):
            with open(path, newline="") as f:
                rows: List[Row] = [{k: _number(v) for k, v in row.items()} for row in csv.DictReader(f)]
        elif path.lower().endswith(".json"):
            with open(path) as f:
                rows = json.load(f)
            if not isinstance(rows, list) or not all(isinstance(r, dict) for r in rows):
                raise ValueError(f"{path}: a parameter table in JSON is a list of objects")
        else:
            raise ValueError(f"{path}: a parameter table is a .csv or .json file")
        return rows
    rows = [dict(r) for r in source]
    return rows


def _variant_ids(rows: Sequence[Row], id_column: str) -> List[str]:
    ids = [str(r[id_column]) if id_column in r else f"{i:04d}" for i, r in enumerate(rows)]
    for i, vid in enumerate(ids):
        if not _ID.match(vid):
            raise ValueError(f"variant {i}: id {vid!r} is not a file name (letters, digits, '.', '_', '-')")
    seen = set()
    for vid in ids:
        if vid in seen:
            raise ValueError(f"two variants have the id {vid!r}")
        seen.add(vid)
    return ids


def make_variant(part: Callable[..., Any], vid: str, params: Row, formats: Sequence[str],
                 picture: Optional[str], check: bool) -> Tuple[Record, Dict[str, bytes]]:
    """Makes one variant (on a worker): its record and the bytes of its files by extension."""
    start = time.perf_counter()
    record: Record = {"id": vid, "params": params}
    files: Dict[str, bytes] = {}
    try:
        shape = part(**params)
        mesh = shape if isinstance(shape, gestalt.Mesh) else gestalt.Solid(shape).to_mesh()
        for fmt in formats:
            files[fmt] = gestalt.write_mesh_to_bytes(mesh, fmt)
        info = gestalt.info(mesh)
        record.update(triangles=info["triangles"], volume=info["volume"], area=info["area"])
        if check:
            report = gestalt.validate(mesh)
            record["valid"] = report.valid_solid
            record["defects"] = dict(report.counts)
        if picture:
            with tempfile.TemporaryDirectory() as tmp:
                path = os.path.join(tmp, "picture." + picture)
                gestalt.render(mesh, path, style="shaded" if picture == "png" else "hidden-line")
                with open(path, "rb") as f:
                    files[picture] = f.read()
        record["status"] = "ok"
    except Exception as e:  # a failing variant is recorded; KeyboardInterrupt is not caught
        record["status"] = "failed"
        record["error"] = f"{type(e).__name__}: {e}"
        files = {}
    record["seconds"] = time.perf_counter() - start
    return record, files


def _write_atomic(path: str, data: bytes) -> None:
    tmp = path + ".partial"
    with open(tmp, "wb") as f:
        f.write(data)
    os.replace(tmp, path)


def _finished(out: str, vid: str, params: Row, extensions: Sequence[str]) -> Optional[Record]:
    """The record of a variant already made with these parameters, or None."""
    try:
        with open(os.path.join(out, vid + ".json")) as f:
            record = json.load(f)
    except (OSError, ValueError):
        return None
    if record.get("status") != "ok" or record.get("params") != json.loads(json.dumps(params)):
        return None
    if not all(os.path.exists(os.path.join(out, f"{vid}.{ext}")) for ext in extensions):
        return None
    return record


class _Progress:
    def __init__(self, progress: Any, total: int):
        self.done, self.total, self.target = 0, total, progress
        if progress is None:
            self.target = "stderr" if sys.stderr.isatty() else False

    def __call__(self, record: Record) -> None:
        self.done += 1
        if self.target is False:
            return
        if self.target == "stderr":
            end = "\n" if self.done == self.total else ""
            sys.stderr.write(f"\rgestalt.batch: {self.done}/{self.total} ({record['id']}: {record['status']})\x1b[K{end}")
            sys.stderr.flush()
        elif hasattr(self.target, "update"):
            self.target.update(1)
        else:
            self.target(self.done, self.total, record)


def _summary_csv(records: Sequence[Record], path: str) -> None:
    names: List[str] = []
    for r in records:
        names += [k for k in r["params"] if k not in names]
    columns = ["id", "status", "valid", "triangles", "volume", "seconds", "error"]
    with open(path + ".partial", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns + names)
        for r in records:
            w.writerow([r.get(c, "") for c in columns] + [r["params"].get(n, "") for n in names])
    os.replace(path + ".partial", path)


class _Executor:
    """Dask distributed (given a scheduler) or a local process pool: submit, completion order, cancel."""

    def __init__(self, part: Callable[..., Any], workers: Optional[int], scheduler: Any):
        self.client: Any = None
        self.pool: Any = None
        self.own = False
        if scheduler is not None:
            import distributed  # Debian: python3-distributed

            self.own = not isinstance(scheduler, distributed.Client)
            self.client = distributed.Client(scheduler) if self.own else scheduler
            return
        import concurrent.futures
        import multiprocessing
        import pickle

        try:
            pickle.dumps(part)
        except Exception as e:
            raise TypeError(f"the part function {getattr(part, '__qualname__', part)!r} cannot be sent to worker "
                            f"processes ({e}): define it at module level, or use workers=0 or a Dask scheduler") from e
        context = multiprocessing.get_context("forkserver" if os.name == "posix" else "spawn")
        self.pool = concurrent.futures.ProcessPoolExecutor(max_workers=workers or os.cpu_count(), mp_context=context)

    def submit(self, *args: Any) -> Any:
        if self.client is not None:
            return self.client.submit(make_variant, *args, pure=False)
        return self.pool.submit(make_variant, *args)

    def as_completed(self, futures: List[Any]) -> Iterable[Any]:
        if self.client is not None:
            import distributed

            return distributed.as_completed(futures)
        import concurrent.futures

        return concurrent.futures.as_completed(futures)

    def cancel(self, futures: List[Any]) -> None:
        if self.client is not None:
            self.client.cancel(futures)
        else:
            for f in futures:
                f.cancel()

    def close(self) -> None:
        if self.client is not None and self.own:
            self.client.close()
        if self.pool is not None:
            self.pool.shutdown(wait=True, cancel_futures=True)


def run(part: Callable[..., Any], table: Union[str, os.PathLike, Iterable[Mapping[str, Any]]],
        out: Union[str, os.PathLike], *, formats: Sequence[str] = ("stl",), picture: Optional[str] = None,
        check: bool = True, workers: Optional[int] = None, scheduler: Any = None, progress: Any = None,
        id_column: str = "id") -> Summary:
    """Makes part(**row) for every row of `table` into the folder `out` (see the module's help).
    formats: mesh file extensions ('stl', '3mf', 'glb', ...); picture: None, 'png' or 'svg';
    workers: 0 for a plain loop here, else the local pool's size; scheduler: a Dask address or
    Client; progress: None (stderr if a terminal), False, f(done, total, record) or tqdm-like;
    id_column: the column naming each variant (else its row number, 0000, 0001, ...)."""
    start = time.perf_counter()
    if picture not in (None, "png", "svg"):
        raise ValueError(f"picture is None, 'png' or 'svg', not {picture!r}")
    for fmt in formats:
        gestalt.mesh_format_from_path("x." + fmt)  # an unknown format fails before any work
    rows = read_table(table)
    ids = _variant_ids(rows, id_column)
    params = [{k: v for k, v in r.items() if k != id_column} for r in rows]
    outdir = os.fspath(out)
    os.makedirs(outdir, exist_ok=True)
    extensions = list(formats) + ([picture] if picture else [])
    records: List[Optional[Record]] = [_finished(outdir, vid, p, extensions) for vid, p in zip(ids, params)]
    pending = [i for i, r in enumerate(records) if r is None]
    summary = Summary(records=[], resumed=len(rows) - len(pending))
    report = _Progress(progress, len(pending))

    def store(i: int, record: Record, files: Dict[str, bytes]) -> None:
        for ext, data in files.items():
            _write_atomic(os.path.join(outdir, f"{ids[i]}.{ext}"), data)
        _write_atomic(os.path.join(outdir, ids[i] + ".json"), (json.dumps(record, indent=1) + "\n").encode())
        records[i] = record
        summary.made += 1
        report(record)

    if workers == 0 and scheduler is None:
        for i in pending:
            store(i, *make_variant(part, ids[i], params[i], formats, picture, check))
    elif pending:
        executor = _Executor(part, workers, scheduler)
        futures: Dict[Any, int] = {}
        try:
            for i in pending:
                futures[executor.submit(part, ids[i], params[i], formats, picture, check)] = i
            for future in executor.as_completed(list(futures)):
                store(futures[future], *future.result())
        except BaseException:
            executor.cancel(list(futures))
            raise
        finally:
            executor.close()
    summary.records = [r for r in records if r is not None]
    summary.failed = [r for r in summary.records if r["status"] != "ok"]
    _summary_csv(summary.records, os.path.join(outdir, "summary.csv"))
    _write_atomic(os.path.join(outdir, "summary.json"), (json.dumps(summary.records, indent=1) + "\n").encode())
    summary.seconds = time.perf_counter() - start
    return summary
