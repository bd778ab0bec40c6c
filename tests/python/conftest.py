"""Shared fixtures for the tests of the Python module `gestalt`.

Run with the module on the path, e.g.
    PYTHONPATH=<build>/python /usr/bin/python3 -m pytest -q tests/python
(ctest sets PYTHONPATH and GESTALT_SOURCE_DIR itself).
"""
import importlib.util
import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("GESTALT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def wheel_example():
    """examples/wheel.py loaded as a module (its main() only runs when executed as a script)."""
    path = SOURCE_DIR / "examples" / "wheel.py"
    spec = importlib.util.spec_from_file_location("gestalt_example_wheel", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
