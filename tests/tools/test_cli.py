"""End-to-end tests of the `gestalt` command (path in GESTALT_EXE, set by ctest)."""
import json
import math
import os
import subprocess

import pytest

EXE = os.environ.get("GESTALT_EXE", "build/tools/gestalt")

CUBE_OFF = """OFF
8 12 0
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
3 0 2 1
3 0 3 2
3 4 5 6
3 4 6 7
3 0 1 5
3 0 5 4
3 2 3 7
3 2 7 6
3 1 2 6
3 1 6 5
3 3 0 4
3 3 4 7
"""


def run(*args):
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=120)


@pytest.fixture
def cube(tmp_path):
    path = tmp_path / "cube.off"
    path.write_text(CUBE_OFF)
    return path


def test_info_json_has_the_documented_keys_and_exact_values(cube):
    r = run("info", str(cube), "--json")
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    for key in ("vertices", "triangles", "bbox", "area", "volume", "closed", "manifold", "genus"):
        assert key in info
    assert info["vertices"] == 8 and info["triangles"] == 12
    assert info["area"] == 6.0 and info["volume"] == 1.0
    assert info["closed"] is True and info["manifold"] is True and info["genus"] == 0
    assert info["bbox"] == {"min": [0, 0, 0], "max": [1, 1, 1]}


def test_info_text(cube):
    r = run("info", str(cube))
    assert r.returncode == 0
    assert "genus       0" in r.stdout and "closed      yes" in r.stdout


@pytest.mark.parametrize("ext,ascii", [("stl", False), ("stl", True), ("ply", False), ("ply", True), ("obj", False), ("off", False),
                                       ("3mf", False), ("gltf", False), ("glb", False)])
def test_convert_round_trips_through_every_format(cube, tmp_path, ext, ascii):
    out = tmp_path / f"cube_out.{ext}"
    args = ["convert", str(cube), str(out)] + (["--ascii"] if ascii else [])
    r = run(*args)
    assert r.returncode == 0, r.stderr
    info = json.loads(run("info", str(out), "--json").stdout)
    assert info["vertices"] == 8 and info["triangles"] == 12 and info["volume"] == 1.0 and info["genus"] == 0


def test_convert_to_draco_lossless_and_quantized(cube, tmp_path):
    out = tmp_path / "cube.drc"
    assert run("convert", str(cube), str(out), "--draco-bits", "0").returncode == 0
    info = json.loads(run("info", str(out), "--json").stdout)
    assert info["vertices"] == 8 and info["triangles"] == 12 and info["volume"] == 1.0
    coarse = tmp_path / "coarse.drc"
    assert run("convert", str(cube), str(coarse), "--draco-bits", "4").returncode == 0
    # 0 and 1 are on the 4-bit grid over [0, 1]: corners stay within float rounding.
    assert json.loads(run("info", str(coarse), "--json").stdout)["volume"] == pytest.approx(1.0, abs=1e-6)
    r = run("convert", str(cube), str(tmp_path / "bad.drc"), "--draco-bits", "31")
    assert r.returncode != 0 and "--draco-bits" in r.stderr


def test_check_accepts_a_valid_solid_and_lists_problems_otherwise(cube, tmp_path):
    assert run("check", str(cube)).returncode == 0
    open_cube = tmp_path / "open.off"
    lines = CUBE_OFF.splitlines()
    lines[1] = "8 11 0"
    open_cube.write_text("\n".join(lines[:-1]) + "\n")
    r = run("check", str(open_cube))
    assert r.returncode == 1
    assert "3 x open edge" in r.stdout
    assert r.stdout.count("  open edge") == 3


def test_compare_reports_the_hausdorff_distance_of_a_shifted_cube(cube, tmp_path):
    shifted = tmp_path / "shifted.off"
    lines = CUBE_OFF.splitlines()
    for i in range(2, 10):
        x, y, z = (float(v) for v in lines[i].split())
        lines[i] = f"{x + 0.25} {y} {z}"
    shifted.write_text("\n".join(lines) + "\n")
    r = run("compare", str(cube), str(shifted), "--json")
    assert r.returncode == 0, r.stderr
    c = json.loads(r.stdout)
    for key in ("volume_a", "volume_b", "rel_volume_diff", "area_a", "area_b", "hausdorff", "hausdorff_rel"):
        assert key in c
    assert c["rel_volume_diff"] == 0.0
    assert abs(c["hausdorff"] - 0.25) <= c["hausdorff_bound"] + 1e-12
    assert c["hausdorff_bound"] <= 1e-4 * c["diagonal"]


@pytest.mark.parametrize("command", ["info", "convert", "check", "compare", "render", "terrain", "lsystem", "offset",
                                     "voxelize"])
def test_help_everywhere(command):
    r = run(command, "--help")
    assert r.returncode == 0 and r.stdout.startswith("usage: gestalt " + command)


def one_line_error(r):
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1, r.stderr
    return r.stderr


def test_errors_are_one_line_with_exit_code_2(tmp_path, cube):
    assert "no-such-file.stl" in one_line_error(run("info", str(tmp_path / "no-such-file.stl")))
    assert "unknown command" in one_line_error(run("frobnicate"))
    assert "unknown option" in one_line_error(run("info", str(cube), "--frob"))
    assert ".xyz" in one_line_error(run("convert", str(cube), str(tmp_path / "x.xyz")))
    bad = tmp_path / "bad.off"
    bad.write_text("OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n")
    err = one_line_error(run("info", str(bad)))
    assert "bad.off:4" in err, err
    assert run().returncode == 2


@pytest.mark.parametrize("style,ext", [("hidden-line", "svg"), ("hidden-dashed", "svg"), ("painter", "svg"),
                                       ("hidden-dashed", "png"), ("shaded", "png")])
def test_render_writes_every_style(cube, tmp_path, style, ext):
    out = tmp_path / f"cube-{style}.{ext}"
    r = run("render", str(cube), "-o", str(out), "--style", style, "--view", "iso", "--size", "320x240")
    assert r.returncode == 0, r.stderr
    data = out.read_bytes()
    if ext == "svg":
        text = data.decode()
        assert 'width="320"' in text and 'height="240"' in text
        if style == "painter":
            assert "<polygon" in text
        else:
            assert 'class="visible' in text
            assert ('class="hidden' in text) == (style == "hidden-dashed")
    else:
        assert data[:8] == b"\x89PNG\r\n\x1a\n"


def test_render_silhouette_draws_a_terrain_and_refuses_other_meshes(tmp_path):
    # Given a terrain from `gestalt terrain` (a 33 x 33 grid at level 5), when drawn with the
    # silhouette algorithm from the front, then every one of the 33 curves y = const shows
    # (the front one whole) and nothing is drawn hidden; a mesh off any grid is refused.
    mesh = tmp_path / "terrain.obj"
    assert run("terrain", "-o", str(mesh), "--size", "10", "--tolerance", "0.2", "--seed", "3").returncode == 0
    out = tmp_path / "terrain.svg"
    r = run("render", str(mesh), "-o", str(out), "--style", "silhouette", "--view", "0.2,-1,0.7")
    assert r.returncode == 0, r.stderr
    text = out.read_text()
    assert 'class="visible curve"' in text and 'class="hidden' not in text
    assert text.count("M") >= 33
    assert run("render", str(mesh), "-o", str(tmp_path / "t.png"), "--style", "silhouette").returncode == 0
    bent = tmp_path / "bent.off"
    bent.write_text("OFF\n4 2 0\n0 0 0\n1 0 0\n3 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n")
    assert "evenly spaced" in one_line_error(run("render", str(bent), "-o", str(tmp_path / "b.svg"), "--style", "silhouette"))


def png_rows(path):
    """The rows (bytes, RGBA) of a PNG gestalt wrote (8-bit RGBA, no interlace), via zlib."""
    import struct
    import zlib
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert (depth, colour) == (8, 6)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows, prev = zlib.decompress(idat), 4 * width, [], bytearray(4 * width)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 4] if i >= 4 else 0
            b, c = prev[i], prev[i - 4] if i >= 4 else 0
            p = a + b - c
            pred = [0, a, b, (a + b) // 2, a if abs(p - a) <= min(abs(p - b), abs(p - c)) else (b if abs(p - b) <= abs(p - c) else c)][f]
            line[i] = (line[i] + pred) & 255
        rows.append(bytes(line))
        prev = line
    return rows


def png_pixels(path):
    """The distinct RGB triples of a PNG gestalt wrote."""
    return {row[i:i + 3] for row in png_rows(path) for i in range(0, len(row), 4)}


def test_render_raycast_styles_write_pngs_with_one_colour_per_object(cube, tmp_path):
    # Given two cubes side by side, when ray cast into an object-id image, then the picture has
    # the white background and exactly two object colours; depth and normal images are PNGs.
    other = tmp_path / "other.off"
    lines = CUBE_OFF.splitlines()
    moved = [" ".join(str(float(v) + (3 if k == 0 else 0)) for k, v in enumerate(line.split())) for line in lines[2:10]]
    other.write_text("\n".join(lines[:2] + moved + lines[10:]) + "\n")
    out = tmp_path / "id.png"
    r = run("render", str(cube), str(other), "-o", str(out), "--style", "raycast-id", "--size", "160x120")
    assert r.returncode == 0, r.stderr
    colours = png_pixels(out)
    assert b"\xff\xff\xff" in colours and len(colours) == 3, colours
    for style in ("raycast-depth", "raycast-normal"):
        path = tmp_path / f"{style}.png"
        assert run("render", str(cube), "-o", str(path), "--style", style, "--size", "80x60").returncode == 0
        assert len(png_pixels(path)) > 2
    assert "image" in one_line_error(run("render", str(cube), "-o", str(tmp_path / "x.svg"), "--style", "raycast-id"))


def test_render_shaded_options_lights_shadows_colours(cube, tmp_path):
    # Given a cube over a wide thin slab lit from above, when shaded with hard shadows, then
    # more of the picture is dark than without (the cube's shadow on the slab); a colour given
    # per object shows (the cube's pixels red-dominant); bad values are refused by name.
    slab = tmp_path / "slab.off"
    lines = CUBE_OFF.splitlines()
    scaled = []
    for line in lines[2:10]:
        x, y, z = (float(v) for v in line.split())
        scaled.append(f"{8 * x - 3.5} {8 * y - 3.5} {0.2 * z - 1.5}")
    slab.write_text("\n".join(lines[:2] + scaled + lines[10:]) + "\n")
    def dark(path):
        return sum(1 for row in png_rows(path) for i in range(0, len(row), 4) if max(row[i:i + 3]) < 60)
    common = ["render", str(cube), str(slab), "--style", "shaded", "--size", "160x120", "--view", "1,-1,1.5",
              "--light", "directional:0.2,0.1,1", "--ambient", "0.3", "--color", "#ff0000", "--color", "hsv(0,0,0.9)"]
    plain, shadowed = tmp_path / "plain.png", tmp_path / "shadow.png"
    assert run(*common, "-o", str(plain)).returncode == 0
    r = run(*common, "-o", str(shadowed), "--shadows", "hard", "--material", "0.3,0.7,0.2,10")
    assert r.returncode == 0, r.stderr
    assert dark(shadowed) > dark(plain) + 100
    assert sum(1 for row in png_rows(plain) for i in range(0, len(row), 4) if row[i] > 2 * row[i + 1] + 40) > 60
    # A fully transparent red cube (R_t = 1) shows nothing of its red; half transparent, some.
    def red(path):
        return sum(1 for row in png_rows(path) for i in range(0, len(row), 4) if row[i] > 2 * row[i + 1] + 40)
    clear, half = tmp_path / "clear.png", tmp_path / "half.png"
    assert run(*common, "-o", str(clear), "--transparency", "1").returncode == 0
    assert run(*common, "-o", str(half), "--transparency", "0.5").returncode == 0
    assert red(clear) == 0 and 0 < red(half) <= red(plain)
    textured = tmp_path / "textured.png"
    assert run(*common, "-o", str(textured), "--texture", "checker:0.5", "--bump", "ripple:0.05:0.7").returncode == 0
    assert png_rows(textured) != png_rows(plain)
    for flag, value in (("--light", "sun:1,1,1"), ("--shadows", "yes"), ("--shading", "smooth"), ("--color", "red"),
                        ("--material", "1,2"), ("--transparency", "2"), ("--texture", "wood:1"),
                        ("--bump", "ripple:1:0")):
        err = one_line_error(run(*common, "-o", str(tmp_path / "x.png"), flag, value))
        assert value in err, err


def test_render_refuses_bad_arguments(cube, tmp_path):
    assert "--size" in one_line_error(run("render", str(cube), "-o", str(tmp_path / "x.svg"), "--size", "0x5"))
    assert "style" in one_line_error(run("render", str(cube), "-o", str(tmp_path / "x.svg"), "--style", "fancy"))
    assert "shaded" in one_line_error(run("render", str(cube), "-o", str(tmp_path / "x.svg"), "--style", "shaded"))
    assert ".svg or .png" in one_line_error(run("render", str(cube), "-o", str(tmp_path / "x.jpg")))
    assert "view" in one_line_error(run("render", str(cube), "-o", str(tmp_path / "x.svg"), "--view", "1,2")).lower()


def test_terrain_writes_a_block_that_check_accepts(tmp_path):
    out = tmp_path / "terrain.stl"
    r = run("terrain", "-o", str(out), "--size", "10", "--tolerance", "0.2", "--seed", "3", "--solid")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("terrain: level ")
    bound = float(r.stdout.split("bound ")[1])
    assert 0.0 < bound <= 0.2
    assert run("check", str(out)).returncode == 0
    assert "roughness" in one_line_error(run("terrain", "-o", str(out), "--roughness", "0"))


def test_lsystem_derives_prints_and_writes_tubes(tmp_path):
    r = run("lsystem", "--axiom", "F", "--rule", "F=F+F--F+F", "-n", "2", "--print")
    assert r.returncode == 0, r.stderr
    assert r.stdout == "F+F--F+F+F+F--F+F--F+F--F+F+F+F--F+F\n"
    out = tmp_path / "bush.stl"
    r = run("lsystem", "-o", str(out), "--axiom", "F", "--rule", "F=F[&F][/&F]F", "-n", "3", "--width", "0.2")
    assert r.returncode == 0, r.stderr
    assert "segments 64," in r.stdout
    assert "position 1 is never closed" in one_line_error(run("lsystem", "-o", str(out), "--axiom", "F", "--rule", "F=F[F"))
    assert "X=SUCCESSOR" in one_line_error(run("lsystem", "-o", str(out), "--axiom", "F", "--rule", "FF"))


def test_simplify_writes_a_closed_mesh_within_the_tolerance(tmp_path):
    fine = tmp_path / "fine.stl"
    assert run("terrain", "-o", str(fine), "--size", "10", "--tolerance", "0.001", "--roughness", "2", "--seed", "2",
               "--solid").returncode == 0
    out = tmp_path / "coarse.stl"
    r = run("simplify", str(fine), str(out), "--tolerance", "0.05")
    assert r.returncode == 0, r.stderr
    before, after = (int(v) for v in r.stdout.split("triangles ")[1].split(",")[0].split(" -> "))
    assert after < before / 2
    assert float(r.stdout.split("hausdorff <= ")[1].split(" ")[0]) <= 0.05
    assert "valid closed" in r.stdout
    assert run("check", str(out)).returncode == 0
    # independently measured by `gestalt compare` (the float32 STL rounding adds at most ~1e-6)
    c = run("compare", str(fine), str(out), "--max-hausdorff", "0.0501")
    assert c.returncode == 0, c.stdout + c.stderr
    assert "--tolerance" in one_line_error(run("simplify", str(fine), str(out)))


def test_lsystem_parametric_context_and_zk_rules(tmp_path):
    r = run("lsystem", "--axiom", "A(4)", "--rule", "A(x): x > 1 -> F(x)[+A(x/2)]", "-n", "5", "--print")
    assert r.returncode == 0, r.stderr
    assert r.stdout == "F(4)[+F(2)[+A(1)]]\n"
    r = run("lsystem", "--axiom", "baaa", "--rule", "b < a -> b", "--rule", "b -> a", "-n", "2", "--print")
    assert r.stdout == "aaba\n"
    out = tmp_path / "zk.stl"
    r = run("lsystem", "--zk", "--axiom", "zK", "--rule", "K -> (K)[K]zK", "-n", "3", "--angle", "30", "-o", str(out))
    assert r.returncode == 0, r.stderr
    # each K gives one z and three K per generation: 1 + (1 + 3 + 9) = 14 segments after 3
    assert "segments 14," in r.stdout
    r = run("lsystem", "--axiom", "A(1)", "--rule", "A(x) -> A(x)", "--action", "A=forward(p0*3)", "-n", "1",
            "-o", str(out))
    assert "segments 1," in r.stdout
    assert "rule 0 'A(x): y -> B'" in one_line_error(run("lsystem", "--axiom", "A", "--rule", "A(x): y -> B", "--print"))
    assert "unknown command" in one_line_error(run("lsystem", "--axiom", "A", "--rule", "A -> B", "--action", "A=jump",
                                                   "-o", str(out)))


def test_particles_frames_are_reproducible_and_written_as_pictures_and_meshes(tmp_path):
    # The same frame twice: the same bytes (each frame is computed alone from the seeded hash).
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    for out in (a, b):
        r = run("particles", "--preset", "fountain", "--frame", "12", "--size", "200x150", "-o", str(out))
        assert r.returncode == 0, r.stderr
    assert a.read_bytes() == b.read_bytes()
    # 4000 particles a second for 0.5 s, none dead yet (lifetimes >= 1.7 s)
    assert "t 0.5 s, alive 2000," in r.stdout
    other = tmp_path / "c.png"
    assert run("particles", "--preset", "fountain", "--frame", "12", "--size", "200x150", "--seed", "5",
               "-o", str(other)).returncode == 0
    assert other.read_bytes() != a.read_bytes()
    svg = tmp_path / "f.svg"
    r = run("particles", "--preset", "firework", "--time", "2.5", "-o", str(svg))
    assert r.returncode == 0, r.stderr
    assert 'id="emitter-1"' in svg.read_text()
    stl = tmp_path / "f.stl"
    r = run("particles", "--preset", "fountain", "--frame", "6", "--radius", "0.02", "-o", str(stl))
    assert r.returncode == 0, r.stderr
    alive = int(r.stdout.split("alive ")[1].split(",")[0])
    info = json.loads(run("info", str(stl), "--json").stdout)
    assert info["triangles"] % alive == 0 and info["triangles"] >= 8 * alive
    assert "fountain or firework" in one_line_error(run("particles", "--preset", "rain", "-o", str(stl)))
    assert "--frame" in one_line_error(run("particles", "--preset", "fountain", "--frame", "1.5", "-o", str(stl)))
    assert "nothing to write" in one_line_error(run("particles", "--preset", "fountain", "-o", str(stl)))


def test_offset_grows_the_cube_by_the_distance(cube, tmp_path):
    # The unit cube grown by 0.2: the Minkowski sum, volume 1 + 6 d + 3 pi d^2 + 4/3 pi d^3.
    out = tmp_path / "grown.stl"
    r = run("offset", str(cube), str(out), "--distance", "0.2", "--voxel", "0.04")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("offset: triangles ")
    assert run("check", str(out)).returncode == 0
    info = json.loads(run("info", str(out), "--json").stdout)
    d = 0.2
    assert abs(info["volume"] - (1 + 6 * d + 3 * math.pi * d * d + 4 / 3 * math.pi * d ** 3)) < 2 * 0.04 ** 2 * 10
    assert abs(info["bbox"]["max"][0] - 1.2) < 0.01
    assert "--distance" in one_line_error(run("offset", str(cube), str(out)))
    assert "voxelSize" in one_line_error(run("offset", str(cube), str(out), "--distance", "1", "--voxel", "-1"))


def test_voxelize_brackets_the_volume_and_writes_a_valid_solid(cube, tmp_path):
    out = tmp_path / "cells.stl"
    r = run("voxelize", str(cube), str(out), "--depth", "4")
    assert r.returncode == 0, r.stderr
    lo, hi = (float(x) for x in r.stdout.split("volume in [")[1].rstrip("]\n").split(", "))
    assert lo <= 1.0 <= hi
    assert run("check", str(out)).returncode == 0
    open_off = tmp_path / "open.off"
    open_off.write_text(CUBE_OFF.replace("8 12 0", "8 11 0").rsplit("3 3 4 7", 1)[0])
    assert "open" in one_line_error(run("voxelize", str(open_off), str(out)))


openscad_missing = subprocess.run(["sh", "-c", "command -v openscad"], capture_output=True).returncode != 0


@pytest.mark.skipif(openscad_missing, reason="openscad is not installed")
def test_scad_end_to_end(tmp_path):
    # Given a .scad model with a parameter, a 2D object that OpenSCAD ignores and a timestamp'd
    # surface: convert, info, check and compare read it through openscad's .csg export.
    (tmp_path / "h.dat").write_text("1 2\n3 4\n")
    scad = tmp_path / "part.scad"
    scad.write_text('n = 2;\ncube(n);\nsquare(9);\ntranslate([5, 0, 0]) surface(file = "h.dat");\n')
    env = dict(os.environ, XDG_CACHE_HOME=str(tmp_path / "cache"))
    stl = tmp_path / "part.stl"

    def gestalt(*args):
        return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=120, env=env)

    r = gestalt("convert", str(scad), str(stl), "-D", "n=3")
    assert r.returncode == 0, r.stderr
    assert "warning: ignoring 2D object in the top level" in r.stderr
    info = json.loads(gestalt("info", "--json", str(stl)).stdout)
    assert info["closed"] and abs(info["volume"] - (27 + 2.5)) < 1e-5
    assert json.loads(gestalt("info", "--json", str(scad)).stdout)["volume"] == pytest.approx(8 + 2.5, abs=1e-12)
    assert gestalt("check", str(scad), "-D", "n=3").returncode == 0
    c = json.loads(gestalt("compare", "--json", str(scad), str(stl), "-D", "n=3").stdout)
    assert c["rel_volume_diff"] < 1e-6
    # OpenSCAD's own error, with its line
    bad = tmp_path / "bad.scad"
    bad.write_text("cube(1);\ncube(2)\n")
    r = gestalt("info", str(bad))
    assert r.returncode == 2 and "syntax error" in r.stderr and "bad.scad, line" in r.stderr, r.stderr
    assert gestalt("info", str(scad), "-D", "novalue").returncode != 0
