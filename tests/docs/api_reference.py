#!/usr/bin/env python3
"""The API reference of the Python module, generated from its docstrings by pydoc.

    python3 tests/docs/api_reference.py OUT_DIR

Writes OUT_DIR/gestalt.html and OUT_DIR/gestalt.batch.html (cmake target api_reference; ctest
api_reference checks it): every public name of the module must have a docstring and appear in
the page. Exit 1 naming the first name without one.
"""
import inspect
import os
import pydoc
import sys

import gestalt
import gestalt.batch


def page(module):
    return pydoc.html.page(pydoc.describe(module), pydoc.html.document(module, module.__name__))


def undocumented(module):
    for name in sorted(n for n in dir(module) if not n.startswith("_")):
        obj = getattr(module, name)
        if inspect.ismodule(obj) or not (callable(obj) or inspect.isclass(obj)):
            continue
        if getattr(obj, "__module__", module.__name__) not in (module.__name__, "builtins"):
            continue  # imported from elsewhere (gestalt.batch's typing names)
        doc = inspect.getdoc(obj) or ""
        # pybind11 puts the signature first: a docstring of only a signature says nothing.
        lines = [l for l in doc.splitlines() if l.strip() and not l.startswith(name + "(")]
        if not lines:
            yield name


def main(out):
    os.makedirs(out, exist_ok=True)
    missing = []
    for module in (gestalt, gestalt.batch):
        html = page(module)
        with open(os.path.join(out, module.__name__ + ".html"), "w") as f:
            f.write(html)
        missing += [f"{module.__name__}.{n}" for n in undocumented(module)]
        for name in (n for n in dir(module) if not n.startswith("_") and callable(getattr(module, n))):
            if getattr(getattr(module, name), "__module__", module.__name__) == module.__name__ and name not in html:
                missing.append(f"{module.__name__}.{name} (not in the page)")
    if missing:
        print("undocumented:", ", ".join(missing))
        return 1
    print(f"API reference written to {out}: gestalt.html, gestalt.batch.html")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
