"""gestalt.batch: parameter tables, a plain loop and the local process pool, failures recorded,
resuming, pictures and progress (the Dask run is ctest batch_dask)."""
import csv
import json
import math

import pytest

import gestalt
import gestalt.batch


def plate(side, hole_r=0.0):
    """A square plate side x side x 1, with a square hole of side 2 hole_r (exact volume)."""
    if side <= 0:
        raise ValueError(f"side = {side} is not positive")
    p = gestalt.box([side, side, 1.0])
    if hole_r > 0:
        p = p - gestalt.box([2 * hole_r, 2 * hole_r, 3.0], center=True).translate([side / 2, side / 2, 0.5])
    return p


def test_tables_from_csv_json_and_lists(tmp_path):
    (tmp_path / "t.csv").write_text("id,side,name\na,2,x\nb,2.5,y\n")
    assert gestalt.batch.read_table(tmp_path / "t.csv") == [{"id": "a", "side": 2, "name": "x"},
                                                            {"id": "b", "side": 2.5, "name": "y"}]
    (tmp_path / "t.json").write_text(json.dumps([{"side": 1}]))
    assert gestalt.batch.read_table(str(tmp_path / "t.json")) == [{"side": 1}]
    (tmp_path / "bad.json").write_text("{}")
    with pytest.raises(ValueError, match="a list of objects"):
        gestalt.batch.read_table(tmp_path / "bad.json")
    with pytest.raises(ValueError, match=r"\.csv or \.json"):
        gestalt.batch.read_table(tmp_path / "t.txt")
    assert gestalt.batch.read_table(iter([{"side": 3}])) == [{"side": 3}]


def test_loop_writes_files_records_failures_and_resumes(tmp_path):
    rows = [{"side": 2.0, "hole_r": 0.5}, {"side": -1.0}, {"side": 3.0}]
    calls = []
    s = gestalt.batch.run(plate, rows, tmp_path, workers=0, formats=("stl", "3mf"), picture="png",
                          progress=lambda done, total, r: calls.append((done, total, r["id"])))
    assert (s.made, s.ok, s.resumed) == (3, 2, 0)
    assert calls == [(1, 3, "0000"), (2, 3, "0001"), (3, 3, "0002")]
    assert [r["id"] for r in s.failed] == ["0001"]
    assert s.failed[0]["error"] == "ValueError: side = -1.0 is not positive"
    ok = json.loads((tmp_path / "0000.json").read_text())
    assert ok["status"] == "ok" and ok["valid"] and ok["volume"] == pytest.approx(4.0 - 1.0, rel=1e-12)
    assert gestalt.info(gestalt.read_mesh(tmp_path / "0000.3mf"))["volume"] == pytest.approx(3.0, rel=1e-12)
    assert (tmp_path / "0002.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not (tmp_path / "0001.stl").exists()
    with open(tmp_path / "summary.csv") as f:
        table = list(csv.DictReader(f))
    assert [(r["id"], r["status"], r["side"]) for r in table] == [("0000", "ok", "2.0"), ("0001", "failed", "-1.0"),
                                                                 ("0002", "ok", "3.0")]
    # A rerun redoes only the failed variant and the one whose parameters changed.
    rows[1] = {"side": 1.0}
    rows[2] = {"side": 4.0}

    class Bar:  # tqdm's interface
        n = 0

        def update(self, k):
            self.n += k

    bar = Bar()
    again = gestalt.batch.run(plate, rows, tmp_path, workers=0, formats=("stl", "3mf"), picture="png", progress=bar)
    assert (again.made, again.resumed, again.ok, bar.n) == (2, 1, 3, 2)
    assert json.loads((tmp_path / "0002.json").read_text())["volume"] == pytest.approx(16.0, rel=1e-12)


def test_ids_formats_and_unsendable_functions_fail_before_work(tmp_path):
    with pytest.raises(ValueError, match="variant 0: id 'a/b' is not a file name"):
        gestalt.batch.run(plate, [{"id": "a/b", "side": 1}], tmp_path, workers=0)
    with pytest.raises(ValueError, match="two variants have the id 'x'"):
        gestalt.batch.run(plate, [{"id": "x", "side": 1}, {"id": "x", "side": 2}], tmp_path, workers=0)
    with pytest.raises(gestalt.InvalidInput, match="unknown mesh file extension"):
        gestalt.batch.run(plate, [{"side": 1}], tmp_path, workers=0, formats=("step",))
    with pytest.raises(TypeError, match="cannot be sent to worker processes"):
        gestalt.batch.run(lambda side: plate(side), [{"side": 1}], tmp_path, workers=1)
    assert list(tmp_path.iterdir()) == []


def test_process_pool_gives_the_loops_results(tmp_path):
    rows = [{"id": f"p{i}", "side": 1.0 + i, "hole_r": 0.25} for i in range(6)]
    pool = gestalt.batch.run(plate, rows, tmp_path / "pool", workers=2, progress=False)
    loop = gestalt.batch.run(plate, rows, tmp_path / "loop", workers=0, progress=False)
    assert pool.ok == 6 and [r["id"] for r in pool.records] == [r["id"] for r in loop.records]
    for a, b in zip(pool.records, loop.records):
        assert a["volume"] == b["volume"] == pytest.approx((1.0 + int(a["id"][1:])) ** 2 - 0.25, rel=1e-12)
    assert (tmp_path / "pool" / "p3.stl").read_bytes() == (tmp_path / "loop" / "p3.stl").read_bytes()
    assert math.isfinite(pool.seconds) and "6 variants: 6 ok" in repr(pool)
