#!/usr/bin/env python3
"""Runs the code blocks of a Markdown tutorial in order (ctest docs_tutorial runs docs/TUTORIAL.md).

    python3 tests/docs/run_tutorial.py TUTORIAL.md WORK_DIR GESTALT_EXE_DIR

In WORK_DIR (emptied first): ```python blocks are executed in one namespace (one interpreter,
as a reader pasting them into a session), ```sh blocks by bash with GESTALT_EXE_DIR first on
the PATH (bash -e: a failing command fails the run), and a ```python file=NAME block is saved
as NAME (a module the other blocks import). Other blocks are left alone. Prints each block's
output; exits 1 at the first block that fails, naming its line in the tutorial.
"""
import os
import re
import shutil
import subprocess
import sys
import traceback

FENCE = re.compile(r"^```([^\n`]*)\n(.*?)^```$", re.S | re.M)


def blocks(text):
    for m in FENCE.finditer(text):
        yield text.count("\n", 0, m.start()) + 1, m.group(1).strip(), m.group(2)


def main(tutorial, work, exe_dir):
    with open(tutorial) as f:
        text = f.read()
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    os.chdir(work)
    sys.path.insert(0, work)
    env = dict(os.environ, PATH=exe_dir + os.pathsep + os.environ.get("PATH", ""))
    namespace = {"__name__": "__main__"}
    ran = 0
    for line, info, code in blocks(text):
        kind, _, rest = info.partition(" ")
        print(f"--- {os.path.basename(tutorial)}:{line} ({info or 'plain'})", flush=True)
        if kind == "python" and rest.startswith("file="):
            with open(rest[len("file="):], "w") as f:
                f.write(code)
            continue
        if kind == "python":
            try:
                exec(compile(code, f"{tutorial}:{line}", "exec"), namespace)
            except Exception:
                traceback.print_exc()
                print(f"FAILED: the Python block at {tutorial}:{line}")
                return 1
        elif kind == "sh":
            done = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", code], env=env)
            if done.returncode != 0:
                print(f"FAILED: the sh block at {tutorial}:{line} exited {done.returncode}")
                return 1
        else:
            continue
        ran += 1
        sys.stdout.flush()
    if ran == 0:
        print(f"FAILED: {tutorial} has no python or sh blocks")
        return 1
    print(f"{tutorial}: {ran} blocks ran")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
