"""Progress and cancellation from Python (python/bind_progress.cpp): gestalt.progress callbacks
and tqdm-like bars, a callback that cancels (gestalt.Cancelled) or raises, and Ctrl-C raising
KeyboardInterrupt within 0.5 s in the middle of a long operation."""
import os
import signal
import subprocess
import sys
import time

import pytest

import gestalt

ROW = "union() {\n" + "".join(f"  multmatrix([[1, 0, 0, {1.5 * i}], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {{ sphere(r = 1); }}\n" for i in range(40)) + "}\n"


@pytest.fixture
def row(tmp_path):
    path = tmp_path / "row.csg"
    path.write_text(ROW)
    return path


def test_callback_sees_the_csg_stage_rise_to_the_end(row):
    seen = []
    with gestalt.progress(lambda stage, f: seen.append((stage, f)), interval=0.0):
        part = gestalt.read_csg(row, tolerance=1e-3)
    assert part.volume > 0
    assert seen and {s for s, _ in seen} == {"csg"}
    fractions = [f for _, f in seen]
    assert fractions == sorted(fractions) and 0.0 <= fractions[0] and fractions[-1] <= 1.0


def test_a_callback_returning_false_cancels_and_the_next_call_runs(row):
    with pytest.raises(gestalt.Cancelled, match="cancelled"):
        with gestalt.progress(lambda stage, f: False, interval=0.0):
            gestalt.read_csg(row, tolerance=1e-3)
    assert issubclass(gestalt.Cancelled, gestalt.Error)
    assert gestalt.read_csg(row, tolerance=1e-2).volume > 0


def test_a_callback_that_raises_cancels_with_its_exception(row):
    def broken(stage, fraction):
        raise RuntimeError("the callback broke")

    with pytest.raises(RuntimeError, match="the callback broke"):
        with gestalt.progress(broken, interval=0.0):
            gestalt.read_csg(row, tolerance=1e-3)


def test_a_tqdm_like_bar_gets_percent_updates(row):
    class Bar:
        def __init__(self):
            self.n, self.description, self.resets = 0, None, 0

        def update(self, k):
            assert k > 0
            self.n += k

        def set_description(self, text):
            self.description = text

        def reset(self, total=None):
            assert total == 100
            self.n, self.resets = 0, self.resets + 1

    bar = Bar()
    with gestalt.progress(bar, interval=0.0):
        gestalt.read_csg(row, tolerance=1e-3)
    assert bar.description == "csg" and bar.resets == 1 and bar.n == 100
    with pytest.raises(gestalt.InvalidInput, match="a callable f"):
        gestalt.progress(42)


CHILD = r'''
import sys, time
import gestalt
print("ready", flush=True)
try:
    gestalt.sphere(1.0, 2e-7)   # tens of millions of triangles: many seconds
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted", repr(time.time()), flush=True)
print("recovered", gestalt.info(gestalt.sphere(1.0, 1e-2).mesh)["triangles"] > 0, flush=True)
'''


def test_ctrl_c_raises_keyboard_interrupt_within_half_a_second():
    child = subprocess.Popen([sys.executable, "-c", CHILD], stdout=subprocess.PIPE, text=True, env=os.environ)
    assert child.stdout.readline().strip() == "ready"
    time.sleep(1.0)  # well inside the tessellation
    sent = time.time()
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=60)
    lines = out.split("\n")
    assert lines[0].startswith("interrupted"), out
    assert float(lines[0].split()[1]) - sent < 0.5, out
    assert lines[1] == "recovered True" and child.returncode == 0, out
