#!/usr/bin/env python3
"""Writes the typing stub of the built module: PACKAGE_DIR/__init__.pyi and py.typed (PEP 561).

    PYTHONPATH=<build>/python python3 python/make_stubs.py <build>/python/gestalt

The stub is read from the signatures pybind11 writes as the first line(s) of every docstring
("name(a: T, b: U = ...) -> R", numbered for overloads), never from prose. pybind11's names
that are not typing names are rewritten (TYPE_FIXES; e.g. a path argument also takes a str, a
Tolerance argument also a float; a py::object result is Any). Fails (exit 1) when a signature names a C++ type
("gestalt::BSpline<2>") or the stub does not parse, so a binding whose type has no Python name
is caught at build time. python/CMakeLists.txt runs this after every link of the module; ctest
type-checks the examples against the result with mypy (python_typing).
"""
import ast
import inspect
import pathlib
import re
import sys

MODULE = "gestalt"

# pybind11 2.10 name -> typing name, applied to every annotation.
TYPE_FIXES = [
    (re.compile(r"numpy\.ndarray\[bool\]"), "numpy.typing.NDArray[numpy.bool_]"),
    (re.compile(r"numpy\.ndarray\[(numpy\.\w+)\]"), r"numpy.typing.NDArray[\1]"),
    (re.compile(r"\bnumpy\.ndarray\b(?!\[)"), "numpy.typing.NDArray[Any]"),
    (re.compile(r"\b(float|int|bool|str)\[\d+\]"), r"\1"),  # std::array<T, n>: a list of n
    (re.compile(r"\bos\.PathLike\b"), "Union[str, os.PathLike[str]]"),  # std::filesystem::path
    (re.compile(r"\bhandle\b"), "Any"),
    (re.compile(rf"\b{MODULE}\."), ""),
]
# Implicit conversions the module registers (python/bind_core.cpp): accepted beside the class.
ARGUMENT_FIXES = [
    (re.compile(r"^Tolerance$"), "Union[Tolerance, float]"),
    (re.compile(r"^Optional\[Tolerance\]$"), "Union[Tolerance, float, None]"),
]
CPP_NAME = re.compile(r"\w+::\w+")
SIGNATURE = re.compile(r"^(?:\d+\. )?(\w+)\((.*)\) -> (.+)$")

HEADER = f"""# Generated at build time by python/make_stubs.py from the built module: do not edit.
import builtins
import collections.abc
import os
import types
from typing import Any, Callable, ClassVar, Dict, Iterator, List, Optional, Sequence, Set, Tuple, Union, overload

import numpy
import numpy.typing
"""


def split_top(text, sep=","):
    """Splits at `sep` outside brackets, parentheses and quotes."""
    parts, depth, quote, start = [], 0, None, 0
    for i, c in enumerate(text):
        if quote:
            quote = None if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif c == sep and depth == 0:
            parts.append(text[start:i].strip())
            start = i + 1
    tail = text[start:].strip()
    return parts + [tail] if tail else parts


def fix_type(text):
    for pattern, replacement in TYPE_FIXES:
        text = pattern.sub(replacement, text)
    return text


def parameter(text, first, method):
    """One parameter of a pybind11 signature as stub text; None to drop it (self's type)."""
    if text in ("*", "/") or text.startswith("*"):
        return text.split(":")[0]
    name, _, rest = text.partition(":")
    annotation, has_default, _ = rest.partition(" = ")
    name = name.strip()
    if first and method:
        return name if name in ("self", "cls") else "self"
    annotation = fix_type(annotation.strip())
    for pattern, replacement in ARGUMENT_FIXES:
        annotation = pattern.sub(replacement, annotation)
    return f"{name}: {annotation}" + (" = ..." if has_default else "")


def signatures(doc, name):
    """(parameters text, return text) for each signature line of `name` in a pybind11 docstring."""
    out = []
    for line in (doc or "").splitlines():
        m = SIGNATURE.match(line.strip())
        if m and m.group(1) == name and m.group(2) != "*args, **kwargs":
            out.append((m.group(2), m.group(3)))
    return out


def function(name, doc, indent="", method=False, decorator=None):
    sigs = signatures(doc, name)
    if not sigs:  # no signature pybind11 wrote (a class without a constructor bound)
        params = "self, *args: Any, **kwargs: Any" if method else "*args: Any, **kwargs: Any"
        return [f"{indent}def {name}({params}) -> {'None' if name == '__init__' else 'Any'}: ..."]
    lines = []
    for params, returns in sigs:
        fixed = [q for i, p in enumerate(split_top(params)) if (q := parameter(p, i == 0, method)) is not None]
        if method and (not fixed or fixed[0] != "self"):
            fixed.insert(0, "self")
        if name == "__eq__" or name == "__ne__":
            fixed[1] = fixed[1].split(":")[0] + ": object"
        if len(sigs) > 1:
            lines.append(f"{indent}@overload")
        if decorator:
            lines.append(f"{indent}{decorator}")
        returns = fix_type(returns)
        lines.append(f"{indent}def {name}({', '.join(fixed)}) -> {'Any' if returns == 'object' else returns}: ...")
    return lines


def property_lines(name, prop, indent):
    sigs = signatures((prop.fget.__doc__ or "").replace("(", name + "(", 1), name) if prop.fget else []
    returns = fix_type(sigs[0][1]) if sigs else "Any"
    if prop.fset is not None:
        return [f"{indent}{name}: {returns}"]
    return [f"{indent}@property", f"{indent}def {name}(self) -> {returns}: ..."]


def class_lines(name, cls):
    if issubclass(cls, BaseException):
        bases = ", ".join(b.__name__ if b.__module__ == MODULE else f"builtins.{b.__name__}" for b in cls.__bases__)
        fields = {"ParseError": ["file: Optional[str]", "line: Optional[int]", "column: Optional[int]",
                                 "byte_offset: Optional[int]", "message: str"]}.get(name)
        return [f"class {name}({bases}):"] + [f"    {f}" for f in fields] if fields else [f"class {name}({bases}): ..."]
    lines, indent = [f"class {name}:"], "    "
    members = getattr(cls, "__members__", None)
    if isinstance(members, dict):  # a pybind11 enum
        lines += [f"{indent}{k}: ClassVar[{name}]" for k in members]
        lines += [f"{indent}def __int__(self) -> int: ...", f"{indent}@property",
                  f"{indent}def name(self) -> str: ...", f"{indent}@property", f"{indent}def value(self) -> int: ..."]
    for key, value in sorted(vars(cls).items()):
        if members is not None and key in ("name", "value", "__members__", "__entries"):
            continue
        if key == "__hash__" and value is None:
            lines.append(f"{indent}__hash__: ClassVar[None]  # type: ignore[assignment]")
        elif key.startswith("__") and key not in ("__init__", "__call__", "__iter__", "__next__", "__len__",
                                                  "__getitem__", "__setitem__", "__contains__", "__enter__",
                                                  "__exit__", "__eq__", "__add__", "__sub__", "__and__",
                                                  "__mul__", "__matmul__", "__getstate__", "__setstate__"):
            continue
        elif isinstance(value, staticmethod):
            lines += function(key, value.__func__.__doc__, indent, decorator="@staticmethod")
        elif isinstance(value, property):
            lines += property_lines(key, value, indent)
        elif type(value).__name__ == "pybind11_static_property":
            lines.append(f"{indent}{key}: ClassVar[{type(getattr(cls, key)).__name__}]")
        elif callable(value) and not inspect.isclass(value):
            lines += function(key, value.__doc__, indent, method=True)
        elif not key.startswith("_") and not inspect.isclass(value):
            lines.append(f"{indent}{key}: ClassVar[{type(value).__name__}]")
    return lines if len(lines) > 1 else lines + [f"{indent}..."]


def stub(module):
    lines = HEADER.splitlines()
    for name, value in sorted(vars(module).items()):
        if name.startswith("__") and name not in ("__version__",):
            continue
        if inspect.isclass(value):
            lines += [""] + class_lines(name, value)
        elif inspect.ismodule(value):
            lines.append(f"{name}: types.ModuleType")
        elif callable(value):
            lines += [""] + function(name, value.__doc__)
        else:
            lines.append(f"{name}: {type(value).__name__}")
    return "\n".join(lines) + "\n"


def main(argv):
    if len(argv) != 2:
        print("usage: make_stubs.py PACKAGE_DIR", file=sys.stderr)
        return 2
    package = pathlib.Path(argv[1])
    import gestalt  # noqa: E402 (from PYTHONPATH, as built)
    text = stub(gestalt)
    bad = sorted({m.group(0) for m in CPP_NAME.finditer(text)})
    if bad:
        print(f"make_stubs.py: C++ type names in Python signatures (bind the type or convert it): {', '.join(bad)}",
              file=sys.stderr)
        return 1
    try:
        ast.parse(text)
    except SyntaxError as e:
        print(f"make_stubs.py: the generated stub does not parse: line {e.lineno}: {e.msg}: {e.text}", file=sys.stderr)
        return 1
    (package / "__init__.pyi").write_text(text)
    (package / "py.typed").write_text("")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
