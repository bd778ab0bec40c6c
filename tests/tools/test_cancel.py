"""Ctrl-C and progress in the `gestalt` command: SIGINT cancels a long convert within 0.5 s (exit
130, no output file, nothing else left behind); a terminal sees a progress line, --quiet none."""
import os
import pty
import signal
import subprocess
import time

EXE = os.environ.get("GESTALT_EXE", "build/tools/gestalt")
PART = "difference() {\n  sphere(r = 10);\n  cylinder(h = 30, r1 = 5, r2 = 5, center = true);\n}\n"


def test_sigint_cancels_a_long_convert_and_writes_nothing(tmp_path):
    (tmp_path / "part.csg").write_text(PART)
    # Within chordal 1e-5 the sphere alone has millions of triangles: tens of seconds of work
    # (past the default per-primitive limit, docs/LIMITS.md: raised here).
    child = subprocess.Popen([EXE, "convert", "part.csg", "part.stl", "--tolerance", "1e-5",
                              "--max-primitive-triangles", "100000000"], cwd=tmp_path,
                             stderr=subprocess.PIPE, text=True)
    time.sleep(1.5)
    assert child.poll() is None, "finished before it could be cancelled"
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    _, err = child.communicate(timeout=60)
    elapsed = time.monotonic() - sent
    assert child.returncode == 130, err
    assert err.strip() == "gestalt convert: cancelled", err
    assert elapsed < 0.5, elapsed
    assert sorted(p.name for p in tmp_path.iterdir()) == ["part.csg"]


def run_on_terminal(args, cwd):
    """Runs the command with stderr on a pseudo-terminal; returns (exit code, what it showed)."""
    main, side = pty.openpty()
    child = subprocess.Popen([EXE, *args], cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=side)
    os.close(side)
    shown = b""
    while True:
        try:
            data = os.read(main, 4096)
        except OSError:  # the child closed the terminal
            break
        if not data:
            break
        shown += data
    os.close(main)
    return child.wait(timeout=120), shown.decode()


def test_a_terminal_sees_progress_and_quiet_turns_it_off(tmp_path):
    (tmp_path / "part.csg").write_text(PART)
    rc, shown = run_on_terminal(["convert", "part.csg", "part.stl", "--tolerance", "2e-4"], tmp_path)
    assert rc == 0, shown
    assert "\rgestalt convert: csg " in shown and "%" in shown, repr(shown)
    assert shown.endswith("\r\x1b[K"), repr(shown)  # the line is cleared at the end
    rc, shown = run_on_terminal(["convert", "part.csg", "part2.stl", "--tolerance", "2e-4", "--quiet"], tmp_path)
    assert rc == 0 and shown == "", repr(shown)
