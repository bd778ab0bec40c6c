#!/usr/bin/env python3
"""The Python module installed by `cmake --install` into fresh virtual environments, used from
outside the source and build trees (registered with ctest as python_venv_install).

    python3 tests/package/python_venv.py BUILD_DIR WORK_DIR

1. A venv with --system-site-packages (numpy, mypy from Debian): gestalt imports from the
   venv's site-packages, a CSG part has its analytic volume, and mypy type-checks a script
   against the installed stub (py.typed), rejecting a wrongly typed call.
2. A venv without system packages (no numpy): gestalt imports, the numpy-free API works, and an
   array result raises ImportError naming numpy.
Exit 0 when every check holds; the first failure is printed.
"""
import os
import pathlib
import shutil
import subprocess
import sys

CHECK_WITH_NUMPY = r'''
import math, pathlib, sys
import numpy
import gestalt
site = pathlib.Path(sys.argv[1]).resolve()
where = pathlib.Path(gestalt.__file__).resolve()
assert site in where.parents, f"gestalt imported from {where}, not from the venv {site}"
assert (where.parent / "py.typed").exists() and (where.parent / "__init__.pyi").exists(), "stub or py.typed missing"
box = gestalt.Solid(gestalt.box(2.0, center=True))
hole = gestalt.Solid(gestalt.cylinder(0.5, 3.0, gestalt.Tolerance(chordal=1e-4), center=True).mesh)
part = box - hole
exact = 8.0 - math.pi * 0.25 * 2.0
assert exact <= part.volume <= exact + 2 * math.pi * 0.5 * 1e-4 * 2.0, part.volume
assert gestalt.box(1.0).positions.shape == (8, 3)
print("with numpy: imported from", where.parent, "volume", part.volume)
'''

CHECK_WITHOUT_NUMPY = r'''
import pathlib
import gestalt
try:
    import numpy
    raise SystemExit("numpy is importable in the plain venv")
except ImportError:
    pass
mesh = gestalt.box((1.0, 2.0, 3.0))
moved = mesh.transformed(gestalt.Transform.translate((1.0, 0.0, 0.0)))
assert gestalt.info(moved)["volume"] == 6.0, gestalt.info(moved)
try:
    mesh.positions
    raise SystemExit("mesh.positions worked without numpy")
except ImportError as e:
    assert "numpy" in str(e), str(e)
    error = type(e).__name__
import gestalt.batch
assert pathlib.Path(gestalt.batch.__file__).parent == pathlib.Path(gestalt.__file__).parent, gestalt.batch.__file__
made = gestalt.batch.run(lambda side: gestalt.box(side), [{"side": 2.0}], "batch_out", workers=0, progress=False)
assert made.ok == 1 and made.records[0]["volume"] == 8.0, made.records
print("without numpy: import and numpy-free calls work; arrays raise", error, "; gestalt.batch installed and runs")
'''

TYPED_SCRIPT = '''
import gestalt
mesh: gestalt.Mesh = gestalt.box(1.0)
count: int = mesh.triangle_count
'''
MISTYPED_SCRIPT = TYPED_SCRIPT + 'wrong: str = gestalt.box(1.0).triangle_count\n'


def run(cmd, cwd, env=None, expect=0):
    done = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    if done.returncode != expect:
        raise SystemExit(f"python_venv.py: {' '.join(map(str, cmd))} exited {done.returncode} "
                         f"(expected {expect}):\n{done.stdout}{done.stderr}")
    return done.stdout


def make_venv(path, system_site, work):
    args = [sys.executable, "-m", "venv", "--without-pip"] + (["--system-site-packages"] if system_site else [])
    run(args + [str(path)], cwd=work)
    python = path / "bin" / "python"
    site = run([python, "-c", "import sysconfig; print(sysconfig.get_path('platlib'))"], cwd=work).strip()
    return python, site


def main(argv):
    if len(argv) != 3:
        print("usage: python_venv.py BUILD_DIR WORK_DIR", file=sys.stderr)
        return 2
    build, work = pathlib.Path(argv[1]).resolve(), pathlib.Path(argv[2]).resolve()
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "MYPYPATH", "PYTHONHOME")}
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    for name, system_site, check in [("venv", True, CHECK_WITH_NUMPY), ("plain", False, CHECK_WITHOUT_NUMPY)]:
        venv = work / name
        python, site = make_venv(venv, system_site, work)
        run(["cmake", "--install", str(build), "--component", "python", "--prefix", str(venv)], cwd=work)
        print(run([python, "-c", check, site], cwd=work, env=env), end="")
    # mypy from the venv finds the installed package through py.typed.
    python = work / "venv" / "bin" / "python"
    (work / "typed.py").write_text(TYPED_SCRIPT)
    (work / "mistyped.py").write_text(MISTYPED_SCRIPT)
    mypy = [python, "-m", "mypy", "--no-incremental", "--cache-dir", str(work / ".mypy_cache")]
    run(mypy + ["typed.py"], cwd=work, env=env)
    out = run(mypy + ["mistyped.py"], cwd=work, env=env, expect=1)
    if 'Incompatible types in assignment (expression has type "int", variable has type "str")' not in out:
        raise SystemExit(f"python_venv.py: mypy did not report the wrong type:\n{out}")
    print("mypy: the installed stub types a script and rejects a wrong one")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
