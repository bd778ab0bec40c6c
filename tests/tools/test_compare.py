"""`gestalt compare` for CI: the default accuracy, --max-hausdorff and --max-volume-diff."""
import json
import os
import subprocess

import pytest

EXE = os.environ.get("GESTALT_EXE", "build/tools/gestalt")

# The unit cube as OFF with its corners moved by (dx, 0, 0) and x scaled by sx: exact decimals.
FACES = ["3 0 2 1", "3 0 3 2", "3 4 5 6", "3 4 6 7", "3 0 1 5", "3 0 5 4",
         "3 2 3 7", "3 2 7 6", "3 1 2 6", "3 1 6 5", "3 3 0 4", "3 3 4 7"]
CORNERS = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]


def cube(path, dx=0.0, sx=1.0):
    lines = ["OFF", "8 12 0"] + [f"{x * sx + dx!r} {y} {z}" for x, y, z in CORNERS] + FACES
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def run(*args):
    return subprocess.run([EXE, "compare", *args], capture_output=True, text=True, timeout=120)


def test_default_accuracy_is_one_percent_of_the_distance(tmp_path):
    # Given two cubes 1e-5 apart (diagonal ~1.7: the old default 1e-4 of it was 17 times the distance)
    a, b = cube(tmp_path / "a.off"), cube(tmp_path / "b.off", dx=1e-5)
    c = json.loads(run(a, b, "--json").stdout)
    # Then the bound is within 1% of the distance, and brackets the exact 1e-5
    assert c["hausdorff_bound"] <= 0.01 * c["hausdorff"]
    assert abs(c["hausdorff"] - 1e-5) <= c["hausdorff_bound"]
    # and identical files are 0 within 1e-9 of the diagonal
    same = json.loads(run(a, a, "--json").stdout)
    assert same["hausdorff"] <= 1e-9 * same["diagonal"] and same["hausdorff_bound"] <= 1e-9 * same["diagonal"]
    # --rel-error asks for the diagonal-relative accuracy instead
    coarse = json.loads(run(a, b, "--json", "--rel-error", "1e-2").stdout)
    assert coarse["hausdorff_bound"] <= 1e-2 * coarse["diagonal"]


def test_max_hausdorff_exits_1_with_the_figure(tmp_path):
    a, b = cube(tmp_path / "a.off"), cube(tmp_path / "b.off", dx=1e-5)
    assert run(a, b, "--max-hausdorff", "2e-5").returncode == 0
    r = run(a, b, "--max-hausdorff", "5e-6")
    assert r.returncode == 1
    assert r.stderr == "gestalt compare: hausdorff 1e-05 (at least 1e-05) exceeds --max-hausdorff 5e-06\n", r.stderr
    # A limit inside the default bracket is decided by refining: 1.005e-5 is above the distance
    assert run(a, b, "--max-hausdorff", "1.00005e-5").returncode == 0
    assert run(a, b, "--max-hausdorff", "0.99995e-5").returncode == 1


def test_max_volume_diff(tmp_path):
    a, b = cube(tmp_path / "a.off"), cube(tmp_path / "b.off", sx=1.01)  # volume 1.01: 0.0099 relative
    assert run(a, b, "--max-volume-diff", "0.01").returncode == 0
    r = run(a, b, "--max-volume-diff", "0.005", "--max-hausdorff", "1")
    assert r.returncode == 1
    assert r.stderr == "gestalt compare: relative volume difference 0.00990099 exceeds --max-volume-diff 0.005\n"


@pytest.mark.parametrize("flag", ["--max-hausdorff", "--max-volume-diff"])
def test_bad_limits_are_usage_errors(tmp_path, flag):
    a = cube(tmp_path / "a.off")
    for value in ("-1", "x", "nan"):
        r = run(a, a, flag, value)
        assert r.returncode == 2 and f"{flag} needs a number >= 0, got '{value}'" in r.stderr, r.stderr
