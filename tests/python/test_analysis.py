"""Measures, validation, welding, Hausdorff distance, and the info / compare dicts."""
import json

import numpy as np
import pytest

import gestalt

INFO_KEYS = {"vertices", "triangles", "bbox", "area", "volume", "closed", "manifold", "genus", "components", "euler",
             "open_edges", "boundary_loops", "non_manifold_edges", "non_manifold_vertices"}
COMPARE_KEYS = {"volume_a", "volume_b", "rel_volume_diff", "area_a", "area_b", "rel_area_diff", "hausdorff",
                "hausdorff_bound", "hausdorff_rel", "diagonal"}


def open_box():
    m = gestalt.box((1, 1, 1))
    return gestalt.Mesh(m.positions, m.triangles[1:])


def test_measures_of_a_box():
    m = gestalt.box((1, 2, 3))
    assert gestalt.area(m) == pytest.approx(22.0)
    assert gestalt.signed_volume(m) == pytest.approx(6.0)
    np.testing.assert_allclose(gestalt.centroid(m), (0.5, 1.0, 1.5), atol=1e-15)
    t = gestalt.topology(m)
    assert (t.vertices, t.edges, t.faces, t.components, t.euler, t.genus) == (8, 18, 12, 1, 2, 0)


def test_validate_reports_defects_as_text():
    good = gestalt.validate(gestalt.box(1.0))
    assert good.closed and good.manifold and good.oriented and good.valid_solid and good.defects == []
    bad = gestalt.validate(open_box())
    assert not bad.closed and not bad.valid_solid
    assert bad.counts["open edge"] == 3
    assert all(isinstance(d, str) for d in bad.defects) and any("open edge" in d for d in bad.defects)
    inward = gestalt.validate(gestalt.box(1.0).flipped())
    assert inward.closed and not inward.oriented and inward.counts["inward orientation"] == 1
    assert len(gestalt.validate(open_box(), max_defects_per_kind=1).defects) == 1


def test_validate_finds_self_intersections_unless_told_not_to():
    two = gestalt.box(1.0)
    two.append(gestalt.box(1.0).transformed(gestalt.Transform.translate((0.5, 0.5, 0.5))))
    assert gestalt.validate(two).counts["self-intersection"] > 0
    assert gestalt.validate(two, self_intersections=False).counts["self-intersection"] == 0


def test_weld_merges_equal_positions():
    soup = gestalt.box(1.0)
    p, t = soup.positions, soup.triangles
    unwelded = gestalt.Mesh(p[t.reshape(-1)], np.arange(36).reshape(12, 3))
    w = gestalt.weld(unwelded)
    assert w.mesh.vertex_count == 8 and w.merged_vertices == 28 and w.dropped_triangles == 0
    assert w.remap.shape == (36,) and w.remap.max() == 7
    assert gestalt.validate(w.mesh).valid_solid


def test_hausdorff_of_moved_boxes():
    a = gestalt.box(1.0)
    b = a.transformed(gestalt.Transform.translate((0.25, 0, 0)))
    h = gestalt.hausdorff(a, b)
    assert h.lower <= 0.25 + 1e-12 and h.upper >= 0.25 - 1e-12
    assert abs(h.value - 0.25) <= h.bound + 1e-12 and h.converged
    assert h.from_point.shape == (3,)
    assert gestalt.hausdorff(a, a.copy()).value == pytest.approx(0.0, abs=1e-9)
    # Distances between the surfaces: the small box's far corner is 0.5 from the big box's
    # faces, the big box's far corner sqrt(3 / 4) from the small box.
    small = gestalt.box(0.5)
    assert gestalt.one_sided_hausdorff(small, a).value == pytest.approx(0.5, abs=1e-4)
    assert gestalt.one_sided_hausdorff(a, small).value == pytest.approx(0.75**0.5, abs=1e-4)
    with pytest.raises(gestalt.InvalidInput):
        gestalt.hausdorff(a, gestalt.Mesh())


def test_info_has_the_keys_and_values_of_info_json():
    m = gestalt.box((1, 2, 3))
    d = gestalt.info(m)
    assert set(d) == INFO_KEYS
    assert d == json.loads(gestalt.info_json(m))
    assert d["vertices"] == 8 and d["triangles"] == 12 and d["genus"] == 0
    assert d["bbox"] == {"min": [0.0, 0.0, 0.0], "max": [1.0, 2.0, 3.0]}
    assert d["closed"] is True and d["manifold"] is True
    assert d["volume"] == pytest.approx(6.0) and d["area"] == pytest.approx(22.0)
    opened = gestalt.info(open_box())
    assert opened["closed"] is False and opened["genus"] is None
    # Why: one triangle missing leaves its 3 edges open, in one loop.
    assert (opened["open_edges"], opened["boundary_loops"], opened["non_manifold_vertices"]) == (3, 1, 0)
    assert "closed      no  (3 open edges in 1 boundary loop)" in gestalt.info_text(open_box())
    # Two triangles touching in one vertex: 6 open edges in one chain through it, a non-manifold vertex.
    bowtie = gestalt.Mesh(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]], float), [[0, 1, 2], [0, 3, 4]])
    d = gestalt.info(bowtie)
    assert (d["open_edges"], d["boundary_loops"], d["non_manifold_vertices"], d["non_manifold_edges"]) == (6, 1, 1, 0)
    assert "1 vertex where sheets touch in one point, first at (0, 0, 0)" in gestalt.info_text(bowtie)
    assert gestalt.info(gestalt.Mesh())["bbox"] is None
    assert "vertices    8" in gestalt.info_text(m)


def test_compare_has_the_keys_and_values_of_compare_json():
    a = gestalt.box(1.0)
    b = gestalt.box(1.1)
    d = gestalt.compare(a, b)
    assert set(d) == COMPARE_KEYS
    assert d == json.loads(gestalt.compare_json(a, b))
    assert d["volume_a"] == pytest.approx(1.0) and d["volume_b"] == pytest.approx(1.331)
    assert d["rel_volume_diff"] == pytest.approx(0.331 / 1.331)
    assert d["hausdorff"] == pytest.approx(0.1 * 3**0.5, abs=d["hausdorff_bound"] + 1e-12)
    assert d["hausdorff_rel"] == pytest.approx(d["hausdorff"] / d["diagonal"])
    assert "hausdorff" in gestalt.compare_text(a, b)


def test_compare_defaults_are_the_commands_bound_within_one_percent():
    # Given two tessellations of one sphere, compare's bound is <= 1% of the distance (or 1e-9 of
    # the diagonal), as `gestalt compare` prints; the old default (1e-4 of the diagonal) was 19%.
    a = gestalt.sphere(3.0, 0.01).mesh
    b = gestalt.openscad_sphere(3.0, fn=64)
    d = gestalt.compare(a, b)
    assert d["hausdorff_bound"] <= max(0.01 * d["hausdorff"], 1e-9 * d["diagonal"]) * (1 + 1e-12)
    assert d["hausdorff"] > 0.001
    coarse = gestalt.compare(a, b, relative_error=1e-4, distance_relative_error=0.0)
    assert coarse["hausdorff_bound"] > d["hausdorff_bound"]
