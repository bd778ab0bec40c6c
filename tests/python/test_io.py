"""Mesh files: round trips through every format, and broken files as gestalt.ParseError."""
import errno
import json
import pathlib

import numpy as np
import pytest

import gestalt

FORMATS = [("stl", True), ("stl", False), ("obj", True), ("ply", True), ("ply", False), ("off", True), ("3mf", True)]


def sample_mesh():
    """A closed mesh with coordinates that need all 17 digits (binary STL rounds them to float32)."""
    m = gestalt.sphere(1.0, gestalt.Tolerance(chordal=1e-2)).mesh.transformed(
        gestalt.Transform.translate((0.1, 1.0 / 3.0, -2.0)) * gestalt.Transform.rotate(0.7, (1, 2, 3)))
    return m


def triangles_by_position(m):
    """The triangles as sets of corner coordinates, rotated to start at the smallest corner."""
    out = set()
    for tri in m.triangles:
        corners = [tuple(m.positions[i]) for i in tri]
        k = corners.index(min(corners))
        out.add(tuple(corners[k:] + corners[:k]))
    return out


@pytest.mark.parametrize("ext, binary", FORMATS)
def test_round_trip_is_exact(tmp_path, ext, binary):
    # Given a mesh, when written and read back, then the geometry is the same to the last bit.
    m = sample_mesh()
    path = tmp_path / f"mesh.{ext}"
    gestalt.write_mesh(m, path, binary=binary)
    back = gestalt.read_mesh(str(path))
    assert back.triangle_count == m.triangle_count
    if ext == "stl":  # a triangle soup: welded on read, so compare by position
        if binary:  # binary STL stores float32
            m.positions = m.positions.astype(np.float32).astype(np.float64)
        assert back.vertex_count == m.vertex_count
        assert triangles_by_position(back) == triangles_by_position(m)
    else:
        np.testing.assert_array_equal(back.positions, m.positions)
        np.testing.assert_array_equal(back.triangles, m.triangles)
    assert gestalt.validate(back).closed


@pytest.mark.parametrize("ext, binary", FORMATS)
def test_bytes_round_trip_matches_the_file(tmp_path, ext, binary):
    m = gestalt.box((1, 2, 3))
    data = gestalt.write_mesh_to_bytes(m, ext, binary=binary)
    assert isinstance(data, bytes)
    path = tmp_path / f"box.{ext}"
    gestalt.write_mesh(m, path, binary=binary)
    assert path.read_bytes() == data
    back = gestalt.read_mesh_from_bytes(data, ext)
    assert gestalt.signed_volume(back) == pytest.approx(6.0, rel=1e-15)


def test_format_names():
    assert gestalt.mesh_format_from_path("a/b/C.STL") == "stl"
    assert gestalt.mesh_format_from_path(pathlib.Path("x.off")) == "off"
    with pytest.raises(gestalt.InvalidInput):
        gestalt.mesh_format_from_path("x.step")
    with pytest.raises(gestalt.InvalidInput, match="unknown format 'step'"):
        gestalt.write_mesh_to_bytes(gestalt.box(1.0), "step")


BROKEN = {
    "ascii.stl": b"solid broken\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 zero\n",
    "truncated.stl": b"\0" * 80 + (5).to_bytes(4, "little") + b"\0" * 60,
    "garbage.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n",
    "nan.obj": b"v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    "counts.ply": b"ply\nformat ascii 1.0\nelement vertex 1000000\nproperty float x\nproperty float y\n"
                  b"property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n",
    "header.off": b"OFF\n3 1 zero\n",
}


@pytest.mark.parametrize("name", sorted(BROKEN))
def test_broken_file_raises_parse_error_naming_the_file(tmp_path, name):
    path = tmp_path / name
    path.write_bytes(BROKEN[name])
    with pytest.raises(gestalt.ParseError) as info:
        gestalt.read_mesh(path)
    e = info.value
    assert str(path) in str(e)
    assert e.file == str(path)
    assert isinstance(e, gestalt.Error) and e.message and e.message in str(e)
    assert e.line is not None or e.byte_offset is not None


def test_bytes_parse_error_uses_the_given_name():
    with pytest.raises(gestalt.ParseError, match="^in-memory.obj"):
        gestalt.read_mesh_from_bytes(b"f 1 2 3\n", "obj", "in-memory.obj")


def test_missing_file_and_unwritable_path_are_errors(tmp_path):
    with pytest.raises(gestalt.Error, match="missing.stl"):
        gestalt.read_mesh(tmp_path / "missing.stl")
    with pytest.raises(gestalt.Error):
        gestalt.write_mesh(gestalt.box(1.0), tmp_path / "no" / "such" / "dir" / "box.stl")


def test_writing_a_mesh_with_bad_indices_raises_invalid_input(tmp_path):
    m = gestalt.box(1.0)
    m.triangles[3, 1] = 100
    with pytest.raises(gestalt.InvalidInput, match="refers to vertex 100"):
        gestalt.write_mesh(m, tmp_path / "bad.stl")


def nearest_original(m, back):
    """For each vertex of `back`, the index of the nearest vertex of `m` (Draco reorders)."""
    d = ((back.positions[:, None, :] - m.positions[None, :, :]) ** 2).sum(axis=2)
    return d.argmin(axis=1)


@pytest.mark.parametrize("bits", [0, 8, 14])
def test_draco_position_error_within_half_a_quantization_step(tmp_path, bits):
    m = sample_mesh()
    path = tmp_path / "m.drc"
    gestalt.write_mesh(m, path, draco_position_bits=bits)
    back = gestalt.read_mesh(path)
    assert back.triangle_count == m.triangle_count and back.vertex_count == m.vertex_count
    f32 = m.positions.astype(np.float32).astype(np.float64)
    err = np.abs(back.positions - f32[nearest_original(m, back)]).max()
    if bits == 0:
        assert err == 0.0
    else:
        side = (f32.max(axis=0) - f32.min(axis=0)).max()
        assert err <= side / (2**bits - 1) / 2 + 1e-6
    with pytest.raises(gestalt.InvalidInput, match="dracoPositionBits"):
        gestalt.write_mesh_to_bytes(m, "drc", draco_position_bits=40)
    with pytest.raises(gestalt.ParseError, match="junk.drc"):
        gestalt.read_mesh_from_bytes(b"DRACO garbage", "drc", "junk.drc")


@pytest.mark.parametrize("ext", ["gltf", "glb"])
def test_gltf_round_trip_is_float32_with_normals(tmp_path, ext):
    m = sample_mesh()
    m.normals = m.positions / np.linalg.norm(m.positions, axis=1)[:, None]
    path = tmp_path / f"m.{ext}"
    gestalt.write_mesh(m, path)
    assert path.read_bytes() == gestalt.write_mesh_to_bytes(m, ext)
    back = gestalt.read_mesh(path)
    np.testing.assert_array_equal(back.triangles, m.triangles)
    np.testing.assert_array_equal(back.positions, m.positions.astype(np.float32).astype(np.float64))
    np.testing.assert_array_equal(back.normals, m.normals.astype(np.float32).astype(np.float64))
    assert gestalt.mesh_format_from_path(path) == ext
    with pytest.raises(gestalt.ParseError, match=r"bad.gltf: meshes\[0\].primitives\[0\].mode is 1 \(LINES\)"):
        doc = ('{"asset": {"version": "2.0"}, "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 1}]}],'
               ' "accessors": [{"componentType": 5126, "count": 2, "type": "VEC3"}]}')
        gestalt.read_mesh_from_bytes(doc.encode(), "gltf", "bad.gltf")


def test_3mf_errors_name_the_part_and_line():
    data = bytearray(gestalt.write_mesh_to_bytes(gestalt.box(1.0), "3mf"))
    with pytest.raises(gestalt.ParseError, match=r"cut.3mf: byte \d+: .*end-of-directory"):
        gestalt.read_mesh_from_bytes(bytes(data[:-40]), "3mf", "cut.3mf")


def test_missing_files_are_oserrors(tmp_path):
    # Given paths that do not exist, then every reader raises FileNotFoundError (also gestalt.Error)
    for read, name in ((gestalt.read_mesh, "m.stl"), (gestalt.read_csg, "m.csg"), (gestalt.read_bpt, "m.bpt"),
                       (gestalt.read_png, "m.png")):
        with pytest.raises(FileNotFoundError) as e:
            read(tmp_path / name)
        assert isinstance(e.value, gestalt.FileError) and isinstance(e.value, gestalt.Error)
        assert e.value.errno == errno.ENOENT and e.value.filename == str(tmp_path / name)
        assert str(e.value) == f"[Errno 2] No such file or directory: '{tmp_path / name}'"
    # a folder is an OSError too, and a missing output folder is named
    (tmp_path / "folder.stl").mkdir()
    with pytest.raises(gestalt.FileError, match="Is a directory"):
        gestalt.read_mesh(tmp_path / "folder.stl")
    with pytest.raises(FileNotFoundError, match="the folder '.*nodir' does not exist"):
        gestalt.write_mesh(gestalt.box(1.0), tmp_path / "nodir" / "box.stl")


def test_units_3mf_records_glb_scales_stl_keeps_numbers(tmp_path):
    # Given a unit cube in inches: 3MF says inch and reads as 25.4 mm; read in inches, exactly back.
    cube = gestalt.box(1.0)
    inch = tmp_path / "cube.3mf"
    gestalt.write_mesh(cube, inch, unit="in")
    assert gestalt.read_mesh(inch).bounds().max == pytest.approx([25.4, 25.4, 25.4], rel=0, abs=0)
    np.testing.assert_array_equal(gestalt.read_mesh(inch, unit="in").positions, cube.positions)
    # glTF is metres: a millimetre file (the default) has a root scale of 0.001, read back exactly.
    doc = json.loads(gestalt.write_mesh_to_bytes(cube, "gltf").decode())
    assert doc["nodes"][0]["scale"] == [0.001, 0.001, 0.001]
    assert gestalt.read_mesh_from_bytes(gestalt.write_mesh_to_bytes(cube, "gltf"), "gltf", unit="m").bounds().max \
        == pytest.approx([0.001] * 3, rel=1e-15)
    np.testing.assert_array_equal(gestalt.read_mesh_from_bytes(gestalt.write_mesh_to_bytes(cube, "glb"), "glb").positions,
                                  cube.positions)
    # STL records no unit: the same bytes whatever the unit.
    assert gestalt.write_mesh_to_bytes(cube, "stl", unit="in") == gestalt.write_mesh_to_bytes(cube, "stl")
    with pytest.raises(ValueError, match=r"unknown length unit 'furlong' \(expected um, mm, cm, m, in or ft\)"):
        gestalt.write_mesh(cube, tmp_path / "x.3mf", unit="furlong")


def test_limits_bound_what_a_file_may_expand_to(tmp_path):
    """limits= (docs/LIMITS.md): a $fn sphere at exactly its triangle count reads, one below is
    refused with the estimate; unknown keys and bad values are InvalidInput."""
    path = tmp_path / "s.csg"
    path.write_text("sphere($fn = 64, r = 1);\n")
    count = 2 * 64 * 31 + 2 * 62  # OpenSCAD's bands and two caps
    assert gestalt.read_csg(path, limits={"primitive_triangles": count}).to_mesh().triangle_count == count
    with pytest.raises(gestalt.ParseError, match=r"s.csg:1:1: sphere\(\) would make ~4,092 triangles \(limit 4,091"):
        gestalt.read_csg(path, limits={"primitive_triangles": count - 1})
    gltf = ('{"asset":{"version":"2.0"},"accessors":[{"componentType":5126,"count":31,"type":"VEC3"}],'
            '"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}]}').encode()
    assert gestalt.read_mesh_from_bytes(gltf.replace(b"31", b"30"), "gltf", limits={"triangles": 30}).triangle_count == 10
    with pytest.raises(gestalt.ParseError, match="has count 31 .limit 30 triangles"):
        gestalt.read_mesh_from_bytes(gltf, "gltf", limits={"triangles": 30})
    for bad in ({"triangle": 5}, {"depth": 0}, {"bytes": 1.5}):
        with pytest.raises(gestalt.InvalidInput):
            gestalt.read_mesh_from_bytes(gltf, "gltf", limits=bad)
