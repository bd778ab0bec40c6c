"""Messages and help that tell the truth (issue 15 item 8): every format named, the reason a
file cannot be opened, which folder is missing, no doubled prefixes or spaces."""
import os
import subprocess

EXE = os.environ.get("GESTALT_EXE", "build/tools/gestalt")
CUBE_OFF = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"


def run(*args):
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=120)


def error_line(r):
    assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
    assert "  " not in r.stderr, r.stderr
    return r.stderr


def test_help_names_every_format_and_input_kind():
    text = run("--help").stdout
    for ext in (".stl", ".obj", ".ply", ".off", ".3mf", ".gltf", ".glb", ".drc", ".csg", ".scad", ".bpt", ".svg", ".png"):
        assert ext in text, ext
    assert "STL, OBJ, PLY, OFF (" not in text


def test_unknown_command_hint_has_no_double_space():
    assert error_line(run("frob")) == "gestalt: unknown command 'frob' (see gestalt --help)\n"


def test_unknown_extension_names_every_input_kind(tmp_path):
    err = error_line(run("info", str(tmp_path / "x.xyz")))
    for ext in (".stl", ".3mf", ".drc", ".csg", ".scad", ".bpt"):
        assert ext in err, err


def test_cannot_open_says_why(tmp_path):
    for name in ("missing.stl", "missing.csg", "missing.bpt"):
        err = error_line(run("info", str(tmp_path / name)))
        assert f"cannot open '{tmp_path / name}': No such file or directory" in err, err
    assert "Is a directory" in error_line(run("info", str(tmp_path)))


def test_writing_into_a_missing_folder_names_it(tmp_path):
    cube = tmp_path / "cube.off"
    cube.write_text(CUBE_OFF)
    err = error_line(run("convert", str(cube), str(tmp_path / "nodir" / "out.stl")))
    assert f"the folder '{tmp_path / 'nodir'}' does not exist" in err, err


def test_no_doubled_prefix(tmp_path):
    cube = tmp_path / "cube.off"
    cube.write_text(CUBE_OFF)
    err = error_line(run("render", str(cube), "-o", str(tmp_path / "x.jpg")))
    assert err.startswith("gestalt render: cannot tell") and "render: render:" not in err, err
