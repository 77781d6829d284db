"""Geometry: Plücker line of sight against independent segment–box and half-space clipping tests."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.spatial import ConvexHull

from minlp_track import line_of_sight
from minlp_track.world.entities import Building
from minlp_track.world.geometry import (
    blocked,
    building_faces,
    inflate_footprint,
    inside_buildings,
    plucker,
    points_in_polygon,
    polygon_area,
    polygon_turns,
    polygons_overlap,
    segment_polygon_overlap,
    side,
)

coord = st.floats(-100, 100, allow_nan=False)


def slab_hits_box(a: np.ndarray, b: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> bool:
    """Independent reference: Kay–Kajiya slab test of segment a→b against the open box (lo, hi)."""
    t0, t1 = 0.0, 1.0
    d = b - a
    for k in range(3):
        if abs(d[k]) < 1e-12:
            if not lo[k] < a[k] < hi[k]:
                return False
            continue
        with np.errstate(over="ignore"):
            ta, tb = (lo[k] - a[k]) / d[k], (hi[k] - a[k]) / d[k]
        t0, t1 = max(t0, min(ta, tb)), min(t1, max(ta, tb))
    return t0 < t1


def halfspace_hits_prism(a, b, footprint, height, floor=0.0) -> bool:
    """Independent reference for convex prisms: clip a→b against every half-space (walls, roof,
    and the floor z > floor)."""
    pts = np.asarray(footprint, float)
    e = np.roll(pts, -1, axis=0) - pts
    normals = [np.array([ey, -ex, 0.0]) for ex, ey in e]
    offsets = [-float(n[:2] @ p) for n, p in zip(normals, pts, strict=True)]
    normals += [np.array([0, 0, 1.0]), np.array([0, 0, -1.0])]
    offsets += [-height, floor]
    t0, t1 = 0.0, 1.0
    d = b - a
    for n, off in zip(normals, offsets, strict=True):
        f, df = n @ a + off, n @ d
        if abs(df) < 1e-300:
            df = 0.0
        if df == 0:
            if f >= 0:
                return False
        elif df < 0:
            t0 = max(t0, -f / df)
        else:
            t1 = min(t1, -f / df)
    return t0 < t1


def outside_contract(a, b, building: Building) -> bool:
    """The segment test's contract is end points outside the building (closed, floor included);
    a valid world guarantees it (see geometry's docstring)."""
    return bool(np.any(inside_buildings([building], np.stack([a, b]), 1e-9)))


def box_building(lo, hi) -> Building:
    fp = ((lo[0], lo[1]), (hi[0], lo[1]), (hi[0], hi[1]), (lo[0], hi[1]))
    return Building("b", fp, float(hi[2]))


@st.composite
def box_and_segment(draw):
    x0, x1 = sorted(draw(st.lists(coord, min_size=2, max_size=2, unique=True)))
    y0, y1 = sorted(draw(st.lists(coord, min_size=2, max_size=2, unique=True)))
    assume(x1 - x0 > 1 and y1 - y0 > 1)
    h = draw(st.floats(5, 150))
    a = np.array([draw(coord), draw(coord), draw(st.floats(0, 200))])
    b = np.array([draw(coord), draw(coord), draw(st.floats(0, 200))])
    return np.array([x0, y0, 0.0]), np.array([x1, y1, h]), a, b


@pytest.mark.slow
@settings(max_examples=1500)
@given(box_and_segment())
def test_segment_mode_agrees_with_slab_test(case):
    lo, hi, a, b = case
    assume(not outside_contract(a, b, box_building(lo, hi)))
    # skip grazing cases: the answer must not change when the box shrinks or grows a little
    eps = 1e-6 * (1 + np.abs(hi).max())
    grow = np.array([eps, eps, eps])
    ref = slab_hits_box(a, b, lo, hi)
    assume(ref == slab_hits_box(a, b, lo - grow, hi + grow) == slab_hits_box(a, b, lo + grow, hi - grow))
    faces = building_faces([box_building(lo, hi)])
    assert bool(blocked(a, b, faces, "segment")) == ref


@st.composite
def prism_and_segment(draw):
    pts = np.array(draw(st.lists(st.tuples(coord, coord), min_size=3, max_size=9)))
    try:
        hull = ConvexHull(pts)
    except Exception:
        assume(False)
    fp = pts[hull.vertices]  # scipy returns 2-D hull vertices counter-clockwise
    assume(polygon_area(fp) > 10)
    assume(np.all(polygon_turns(fp) > 1e-6))
    h = draw(st.floats(5, 150))
    a = np.array([draw(coord), draw(coord), draw(st.floats(0, 200))])
    b = np.array([draw(coord), draw(coord), draw(st.floats(0, 200))])
    return fp, h, a, b


@pytest.mark.slow
@settings(max_examples=1000)
@given(prism_and_segment())
def test_segment_mode_agrees_with_halfspace_clipping_on_convex_prisms(case):
    fp, h, a, b = case
    eps = 1e-6 * (1 + np.abs(fp).max())
    ref = halfspace_hits_prism(a, b, fp, h)
    assume(not outside_contract(a, b, Building("p", tuple(map(tuple, fp)), h)))
    assume(ref == halfspace_hits_prism(a, b, inflate_footprint(fp, eps), h + eps, -eps)
           == halfspace_hits_prism(a, b, inflate_footprint(fp, -eps), h - eps, eps))
    faces = building_faces([Building("p", tuple(map(tuple, fp)), h)])
    assert bool(blocked(a, b, faces, "segment")) == ref


@given(box_and_segment())
def test_line_mode_blocks_whenever_segment_mode_does(case):
    lo, hi, a, b = case
    faces = building_faces([box_building(lo, hi)])
    if blocked(a, b, faces, "segment"):
        assert blocked(a, b, faces, "line")


def test_line_mode_falsely_occludes_behind_the_uav():
    wall = box_building(np.array([-10.0, -10.0, 0.0]), np.array([10.0, 10.0, 150.0]))
    faces = building_faces([wall])
    target = np.array([100.0, 0.0, 0.0])
    uav = np.array([50.0, 0.0, 25.0])  # the building is behind the UAV, not between
    assert not blocked(uav, target, faces, "segment")
    assert blocked(uav, target, faces, "line")  # the literal (15)–(25) test says "occluded"
    # behind a ground target the line runs under ground, where no face is: no false occlusion there
    uav_far = np.array([200.0, 0.0, 100.0])
    target_near = np.array([150.0, 0.0, 0.0])
    assert not blocked(uav_far, target_near, faces, "segment")
    assert not blocked(uav_far, target_near, faces, "line")
    across = np.array([-50.0, 0.0, 50.0])  # really between them: both modes agree
    assert blocked(across, target, faces, "segment") and blocked(across, target, faces, "line")


def test_line_of_sight_broadcasts_over_uavs_and_targets(scenario):
    uavs = np.array([[30.0, 30.0, 100.0], [430.0, 370.0, 100.0], [845.0, 800.0, 100.0]])
    targets = np.array([[230.0, 20.0, 0.0], [880.0, 370.0, 0.0], [120.0, 370.0, 0.0],
                        [120.0, 210.0, 0.0]])
    los = line_of_sight(scenario, uavs[:, None, :], targets[None, :, :])
    assert los.shape == (3, 4)
    # along the south street, along the middle street, and anything into B1's interior
    assert los[0, 0] and los[1, 1] and los[1, 2]
    assert not los[:, 3].any()  # (120, 210) is inside building B1's footprint at ground level
    expected = np.array([[line_of_sight(scenario, u, t) for t in targets] for u in uavs])
    np.testing.assert_array_equal(los, expected)


def test_margin_grows_buildings(scenario):
    # a sight line passing 2 m from B1's wall: visible, but not with a 5 m margin
    uav = np.array([195.0, 100.0, 100.0])
    target = np.array([191.0, 320.0, 0.0])
    assert line_of_sight(scenario, uav, target)
    assert not line_of_sight(scenario, uav, target, margin_m=5.0)


def test_plucker_side_operator():
    a, b = np.array([0.0, 0, 0]), np.array([1.0, 0, 0])
    c, d = np.array([0.5, -1, 0]), np.array([0.5, 1, 0])  # crosses the first line
    assert side(plucker(a, b), plucker(c, d)) == pytest.approx(0.0)
    e, f = np.array([0.5, -1, 1]), np.array([0.5, 1, 1])  # passes above it
    s1 = side(plucker(a, b), plucker(e, f))
    assert s1 != 0
    assert side(plucker(a, b), plucker(f, e)) == pytest.approx(-s1)  # reversing flips the sign
    assert side(plucker(e, f), plucker(a, b)) == pytest.approx(s1)  # symmetric


def test_faces_of_a_box_are_the_papers_five_of_four_edges():
    faces = building_faces([box_building(np.zeros(3), np.array([2.0, 1.0, 3.0]))])
    assert faces.n_faces == 5
    assert faces.edge_mask.sum(axis=1).tolist() == [4, 4, 4, 4, 4]
    centre = np.array([1.0, 0.5, 1.5])
    assert np.all(faces.normal @ centre + faces.offset < 0)  # inside: on the inner side of all
    assert np.allclose(np.linalg.norm(faces.normal, axis=1), 1.0)


@given(st.floats(0.1, 20), st.lists(st.tuples(coord, coord), min_size=1, max_size=20))
def test_inflated_footprint_contains_the_margin(margin, pts):
    fp = np.array([[0.0, 0.0], [40.0, 0.0], [50.0, 30.0], [10.0, 40.0]])
    grown = inflate_footprint(fp, margin)
    q = np.array(pts)
    # a point within `margin` (minus a hair) of the original is inside the grown footprint
    from scipy.spatial.distance import cdist

    edges = np.linspace(0, 1, 200)[:, None]
    boundary = np.vstack([fp[k] + edges * (fp[(k + 1) % 4] - fp[k]) for k in range(4)])
    near = (cdist(q, boundary).min(axis=1) < 0.99 * margin) | points_in_polygon(q, fp)
    assert np.all(points_in_polygon(q[near], grown))


def test_polygon_overlap_and_segment_overlap():
    a = np.array([[0.0, 0], [10, 0], [10, 10], [0, 10]])
    assert polygons_overlap(a, a + 5)
    assert not polygons_overlap(a, a + np.array([10.0, 0.0]))  # touching along an edge
    assert not polygons_overlap(a, a + np.array([20.0, 20.0]))
    seg = segment_polygon_overlap(np.array([[-5.0, 5], [-5, 10], [5, 5]]),
                                  np.array([[15.0, 5], [15, 10], [6, 6]]), a)
    assert seg.tolist() == [True, False, True]  # through, along the top edge, wholly inside


def test_inside_buildings_negates_the_big_m_constraint(scenario):
    faces = building_faces(scenario.buildings)
    rng = np.random.default_rng(0)
    p = np.column_stack([rng.uniform(0, 900, 2000), rng.uniform(0, 850, 2000), np.full(2000, 100.0)])
    inside = inside_buildings(scenario.buildings, p)
    # (8)–(9): outside a building iff on the outer side of at least one of its faces
    for h in range(len(scenario.buildings)):
        mine = faces.building == h
        outside_some = np.any(p @ faces.normal[mine].T + faces.offset[mine] > 0, axis=1)
        in_h = inside_buildings([scenario.buildings[h]], p)
        np.testing.assert_array_equal(in_h, ~outside_some)
    assert 0 < inside.sum() < 2000


@pytest.mark.slow
def test_many_buildings_agree_with_slab_test(scenario):
    rng = np.random.default_rng(7)
    n = 20_000
    uav = np.column_stack([rng.uniform(0, 900, n), rng.uniform(0, 850, n), np.full(n, 100.0)])
    tgt = np.column_stack([rng.uniform(0, 900, n), rng.uniform(0, 850, n), np.zeros(n)])
    keep = ~inside_buildings(scenario.buildings, uav) & ~np.any(
        [points_in_polygon(tgt[:, :2], b.footprint_m, 1e-6) for b in scenario.buildings], axis=0)
    uav, tgt = uav[keep], tgt[keep]
    ref = np.zeros(len(uav), dtype=bool)
    for b in scenario.buildings:
        (x0, y0), (x1, y1) = b.footprint_m[0], b.footprint_m[2]
        lo, hi = np.array([x0, y0, 0.0]), np.array([x1, y1, b.height_m])
        ref |= np.array([slab_hits_box(a, c, lo, hi) for a, c in zip(uav, tgt, strict=True)])
    los = line_of_sight(scenario, uav, tgt)
    np.testing.assert_array_equal(los, ~ref)
    assert 0.05 < los.mean() < 0.95  # both outcomes well represented


def test_a_sight_line_exactly_through_two_corner_edges_is_blocked():
    """The exploit of the literal strict encoding: enter and leave through edges, touch no face's
    interior. Faces are closed here, so the building blocks."""
    faces = building_faces([box_building(np.array([2.0, 2.0, 0.0]), np.array([4.0, 4.0, 5.0]))])
    assert blocked(np.array([1.0, 1.0, 0.0]), np.array([5.0, 5.0, 1.0]), faces, "segment")
    assert blocked(np.array([1.0, 1.0, 0.0]), np.array([5.0, 5.0, 1.0]), faces, "line")


@pytest.mark.slow
def test_footprint_distances_against_dense_boundary_sampling(scenario):
    from minlp_track.world.geometry import footprint_distances

    rng = np.random.default_rng(2)
    q = np.column_stack([rng.uniform(-50, 950, 3000), rng.uniform(-50, 900, 3000)])
    d = footprint_distances(q, scenario.buildings)
    s = np.linspace(0, 1, 400)[:, None]
    for h, b in enumerate(scenario.buildings):
        fp = np.asarray(b.footprint_m)
        boundary = np.vstack([fp[k] + s * (fp[(k + 1) % len(fp)] - fp[k]) for k in range(len(fp))])
        ref = np.linalg.norm(q[:, None] - boundary[None], axis=-1).min(axis=1)
        inside = points_in_polygon(q, fp)
        np.testing.assert_allclose(np.abs(d[:, h]), ref, atol=0.5)
        np.testing.assert_array_equal(d[:, h] < 0, inside)


def test_paired_footprint_distances_pick_the_same_numbers(scenario):
    from minlp_track.world.geometry import footprint_distances, paired_footprint_distances

    rng = np.random.default_rng(5)
    pts = rng.uniform(-50, 950, (300, 2))
    which = rng.integers(0, len(scenario.buildings), 300)
    full = footprint_distances(pts, scenario.buildings)
    paired = paired_footprint_distances(pts, scenario.buildings, which)
    assert np.array_equal(paired, full[np.arange(300), which])
