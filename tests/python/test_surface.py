"""Surfaces from Python: Bézier / NURBS patches, the teapot reader and crack-free patch meshes,
the interpolating grid surface, revolution, sweeps and subdivision (kernel/surface,
python/bind_surface.cpp)."""
import math
import os
import pathlib

import numpy as np
import pytest

import gestalt

TEAPOT_CANDIDATES = [
    pathlib.Path(os.environ.get("GESTALT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2])) / ".." / "shared" / "data" / "teapot.bpt",
    pathlib.Path("/work/shared/data/teapot.bpt"),
]


def teapot_path():
    for p in TEAPOT_CANDIDATES:
        if p.exists():
            return p
    pytest.skip("teapot.bpt not found in ../shared/data or /work/shared/data")


def open_edges(mesh):
    """Edges used by exactly one triangle, as an (E, 2) array of vertex indices."""
    tri = np.asarray(mesh.triangles, dtype=np.int64)
    e = np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]])
    key = np.sort(e, axis=1)
    uniq, counts = np.unique(key, axis=0, return_counts=True)
    return uniq[counts == 1]


def patch_edges(patch):
    """The four boundary rows of control points (v = 0, u = 1, v = 1, u = 0)."""
    n, m = patch.degree_u + 1, patch.degree_v + 1
    g = patch.control_points.reshape(n, m, 3)
    return [g[:, 0], g[-1, :], g[:, -1], g[0, :]]


def test_bezier_surface_corners_and_normal():
    # Given a bilinear patch in the plane z = 0, corners are control points, the normal is +z.
    s = gestalt.BezierSurface(1, 1, [[0, 0, 0], [0, 1, 0], [1, 0, 0], [1, 1, 0]])
    np.testing.assert_allclose(s.evaluate(1, 1), [1, 1, 0])
    np.testing.assert_allclose(s.normal(0.3, 0.6), [0, 0, 1])
    d = s.derivatives(0.5, 0.5)
    np.testing.assert_allclose(d["du"], [1, 0, 0])
    np.testing.assert_allclose(d["dv"], [0, 1, 0])
    half = s.sub_patch(0, 0.5, 0, 1)
    np.testing.assert_allclose(half.evaluate(1, 1), [0.5, 1, 0])
    assert not s.is_rational


def test_nurbs_surface_single_span_equals_its_bezier_patch():
    rng = np.random.default_rng(3)
    pts = rng.uniform(-1, 1, (16, 3))
    k = [0, 0, 0, 0, 1, 1, 1, 1]
    ns = gestalt.NurbsSurface.bspline(3, 3, 4, 4, pts, k, k)
    bz = gestalt.BezierSurface(3, 3, pts)
    for u, v in [(0.1, 0.7), (0.5, 0.5), (1.0, 0.0)]:
        np.testing.assert_allclose(ns.evaluate(u, v), bz.evaluate(u, v), atol=1e-14)
    assert len(ns.bezier_patches()) == 1


def test_teapot_has_32_patches_and_tessellates_crack_free():
    patches = gestalt.read_bpt(teapot_path())
    assert len(patches) == 32
    result = gestalt.tessellate_patches(patches, gestalt.Tolerance.chordal_only(1e-2))
    assert 0 < result.chordal_error <= 1e-2
    assert result.shared_edges > 0
    mesh = result.mesh
    # The patch sides shared with another patch (same control points, either direction) ...
    edges = [(i, e) for i, p in enumerate(patches) for e in patch_edges(p)]
    shared = []
    for i, e in edges:
        if np.all(e == e[0]):
            continue  # a collapsed edge (lid top, bottom centre)
        for j, f in edges:
            if j != i and (np.array_equal(e, f) or np.array_equal(e, f[::-1])):
                shared.append(gestalt.Bezier3(e))
                break
    assert len(shared) == result.shared_edges
    # ... carry no open edge of the mesh: every open edge lies on an unshared side.
    pos = np.asarray(mesh.positions)
    for a, b in open_edges(mesh):
        mid = 0.5 * (pos[a] + pos[b])
        for curve in shared:
            lo, hi = curve.control_bounds()
            if np.all(mid >= lo - 1e-2) and np.all(mid <= hi + 1e-2):
                assert curve.closest_point(mid)[2] > 1e-6, "open edge along a shared patch side"
    # Collapsed edges give finite unit normals.
    n = np.asarray(mesh.normals)
    assert np.all(np.isfinite(n))
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-12)


def test_read_bpt_reports_the_line():
    with pytest.raises(gestalt.ParseError) as e:
        gestalt.read_bpt_from_string("1\n1 1\n0 0 0\n1 0 0\n0 1 x\n", "bad.bpt")
    assert e.value.file == "bad.bpt" and e.value.line == 5


def test_interpolate_grid_passes_through_the_points():
    # Given the lecture's 7 x 7 grid of heights, the surface has 36 patches through all points.
    x, y = np.meshgrid(np.arange(7.0), np.arange(7.0), indexing="ij")
    grid = np.stack([x, y, np.sin(x) * np.cos(0.7 * y)], axis=-1)
    patches = gestalt.interpolate_grid(grid)
    assert len(patches) == 36
    for a in range(6):
        for b in range(6):
            p = patches[a * 6 + b]
            np.testing.assert_allclose(p.evaluate(0, 0), grid[a, b], atol=1e-14)
            np.testing.assert_allclose(p.evaluate(1, 1), grid[a + 1, b + 1], atol=1e-14)
    mesh = gestalt.tessellate_patches(patches, gestalt.Tolerance.chordal_only(1e-3)).mesh
    assert len(open_edges(mesh)) > 0  # an open sheet, but without inner cracks:
    assert gestalt.topology(mesh).components == 1


def test_torus_by_revolution_volume_within_the_bound():
    # Given a circle (R = 2, a = 0.5) revolved about z at tolerance 1e-3,
    R, a, tol = 2.0, 0.5, 1e-3
    t = gestalt.revolve(gestalt.circle((R, 0.0), a), tolerance=gestalt.Tolerance.chordal_only(tol))
    # then the mesh is closed and its volume is within area * bound of 2 pi^2 R a^2.
    assert 0 < t.chordal_error <= tol
    assert gestalt.validate(t.mesh).valid_solid
    exact = 2 * math.pi ** 2 * R * a * a
    area = 4 * math.pi ** 2 * R * a
    assert abs(gestalt.signed_volume(t.mesh) - exact) <= area * t.chordal_error * 1.01
    assert gestalt.topology(t.mesh).genus == 1
    assert len(gestalt.revolve_patches(gestalt.circle((R, 0.0), a))) == 16


def test_revolution_refuses_a_profile_crossing_the_axis():
    with pytest.raises(gestalt.InvalidInput):
        gestalt.revolve(gestalt.circle((0.2, 0.0), 0.5))


def test_sweep_of_a_circle_along_a_helix_is_a_closed_tube():
    turns, radius, pitch = 2, 2.0, 1.5
    u = np.linspace(0, 2 * math.pi * turns, 33)
    helix = np.stack([radius * np.cos(u), radius * np.sin(u), pitch * u / (2 * math.pi)], axis=1)
    path = gestalt.Nurbs3.from_bspline(gestalt.BSpline3.clamped(3, helix))
    r = 0.2
    t = gestalt.sweep(gestalt.circle((0, 0), r), path, tolerance=gestalt.Tolerance.chordal_only(1e-3))
    assert gestalt.validate(t.mesh).valid_solid
    length = path.arc_length()
    # Pappus: volume pi r^2 L, within the lateral area times the bound.
    assert abs(gestalt.signed_volume(t.mesh) - math.pi * r * r * length) <= 2 * math.pi * r * length * t.chordal_error
    frames = gestalt.rotation_minimizing_frames(path, list(np.linspace(0, 1, 200)))
    assert gestalt.max_frame_twist(frames) < 0.05


def test_cube_refined_to_level_3_has_386_vertices():
    cube = gestalt.PolygonMesh([[i & 1, (i >> 1) & 1, (i >> 2) & 1] for i in range(8)],
                               [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]])
    fine = gestalt.refine(cube, 3)
    assert fine.vertex_count == 386 and fine.face_count == 384
    pos, nrm = gestalt.limit_points(cube, 2)
    assert pos.shape == nrm.shape == (98, 3)
    assert np.all(pos > 0) and np.all(pos < 1)
    limit = gestalt.subdivision_limit(cube, gestalt.Tolerance.chordal_only(1e-3))
    assert gestalt.validate(limit.mesh).valid_solid and limit.chordal_error <= 1e-3
    # A 5 degree limit at a loose chordal tolerance: more triangles than the chord alone asks,
    # and the reported angle (the largest between neighbouring facet normals) within it.
    loose = gestalt.subdivision_limit(cube, gestalt.Tolerance.chordal_only(1e-2))
    angled = gestalt.subdivision_limit(cube, gestalt.Tolerance(chordal=1e-2, angle=math.radians(5)))
    assert angled.mesh.triangle_count > loose.mesh.triangle_count
    assert 0 < angled.angle_error <= math.radians(5) < loose.angle_error
    with pytest.raises(gestalt.InvalidInput):
        gestalt.refine(cube, 1, scheme="loop")  # quads under Loop


def test_limit_surface_evaluates_the_exact_limit_anywhere():
    # Given the cube cage, when its limit surface is evaluated at a face corner and along an
    # edge shared by two faces, then the corner is the vertex's limit point, both faces agree on
    # the edge, the normal is unit, and a parameter outside the face is refused.
    cube = gestalt.PolygonMesh([[i & 1, (i >> 1) & 1, (i >> 2) & 1] for i in range(8)],
                               [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]])
    s = gestalt.LimitSurface(cube)
    assert s.face_count == 6
    pos, _ = gestalt.limit_points(cube, 0)
    p, n = s.evaluate(0, 0.0, 0.0)
    assert np.allclose(p, pos[0], atol=1e-14) and abs(np.linalg.norm(n) - 1) < 1e-12
    a, _ = s.evaluate(0, 0.0, 0.7)   # face 0's side from vertex 1 to vertex 0, 30% along
    b, _ = s.evaluate(2, 0.7, 0.0)   # face 2's side from vertex 0 to vertex 1, 70% along
    assert np.allclose(a, b, atol=1e-14)
    with pytest.raises(gestalt.InvalidInput):
        s.evaluate(0, 1.5, 0.5)


def test_revolve_with_an_angle_limit_costs_nothing_at_the_rim_crease():
    # Given the vase's profile (a pole at the bottom, a disk cap at the rim: a crease between
    # patches), when revolved with the default 30 degree angle limit and with the chordal limit
    # alone, then both need the same triangles (the cap's pole normals are exact; before, their
    # rounding noise read as a 90 degree turn: 5.6x here, 11.5x at 1e-3), the result is a valid
    # solid within the chordal bound, and the angle limit is met away from the rim.
    profile = [(0.0, 0.0), (0.6, 0.0), (1.0, 0.3), (1.2, 1.0), (0.7, 2.0), (0.45, 2.6), (0.65, 3.0)]
    curve = gestalt.Nurbs2.from_bspline(gestalt.interpolate_cubic_spline(np.array(profile)).to_bspline())
    angled = gestalt.revolve(curve, tolerance=gestalt.Tolerance(chordal=1e-2, angle=math.pi / 6))
    chordal = gestalt.revolve(curve, tolerance=gestalt.Tolerance.chordal_only(1e-2))
    assert angled.mesh.triangle_count <= 1.5 * chordal.mesh.triangle_count
    assert gestalt.validate(angled.mesh).valid_solid
    assert angled.chordal_error <= 1e-2
    assert angled.angle_error <= math.pi / 6
