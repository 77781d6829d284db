"""Comms use the paper's distance ||P_a - P_i|| with P = (x, y, Z); separation (7) stays
horizontal, the conservative reading (a horizontal distance never exceeds the 3-D one)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from minlp_track.estimation.fusion import neighbours
from minlp_track.exact.branch_bound import BoxContext, box_lower_bounds
from minlp_track.exact.shadows import sight_possible
from minlp_track.problem.objective import evaluate, sight_and_fused_information


def _window_with_a_higher_neighbour(make_window, scenario, ahead_m: float, higher_m: float):
    w = make_window(scenario, 2, horizon=2)
    u0, u1 = w.uavs
    u1 = replace(u1, xy_m=(u0.xy_m[0] + ahead_m, u0.xy_m[1]), heading_rad=u0.heading_rad,
                 speed_mps=u0.speed_mps, altitude_m=u0.altitude_m + higher_m, fixed_controls=(),
                 comm_radius_m=350.0)
    return replace(w, uavs=(replace(u0, comm_radius_m=350.0), u1), buildings=())


def test_a_neighbour_within_reach_on_the_ground_but_not_in_the_air_is_out_of_contact(make_window, scenario):
    w = _window_with_a_higher_neighbour(make_window, scenario, 348.0, 40.0)  # 3-D: 350.3 m
    straight = np.array([[[u.speed_mps, 0.0]] * w.horizon_steps for u in w.uavs])
    ev = evaluate(w, straight)
    psi, _ = sight_and_fused_information(w, ev.xy)
    assert not psi[0, 1].any()  # out of contact at every step
    level = replace(w, uavs=(w.uavs[0], replace(w.uavs[1], altitude_m=w.uavs[0].altitude_m)))
    psi_level, _ = sight_and_fused_information(level, evaluate(level, straight).xy)
    assert psi_level[0, 1].any()  # the same ground track at the same altitude is in contact
    assert neighbours(np.array([[0, 0, 100.0], [348, 0, 140.0]]), 350.0).tolist() == [[True, False],
                                                                                    [False, True]]
    assert neighbours(np.array([[0, 0, 100.0], [348, 0, 100.0]]), 350.0).all()


def test_the_bounds_stay_below_sampled_plans_with_the_3d_distance(make_window, scenario):
    w = _window_with_a_higher_neighbour(make_window, scenario, 330.0, 60.0)
    lo, hi = w.control_bounds()
    rng = np.random.default_rng(3)
    ctx = BoxContext.of(w)
    lb, infeasible = box_lower_bounds(ctx, lo[None], hi[None])
    plans = lo + (hi - lo) * rng.random((200, *lo.shape))
    ev = evaluate(w, plans)
    assert not infeasible[0] and np.all(lb[0] <= ev.objective + 1e-12)
    possible = sight_possible(w)
    psi, _ = sight_and_fused_information(w, ev.xy)
    assert not np.any(psi.any(axis=0) & ~possible)  # never proved impossible where a plan sees


def test_separation_is_horizontal_which_is_conservative(make_window, scenario):
    w = make_window(scenario, 2, horizon=1)
    u0, u1 = w.uavs
    eps = w.separation_min_m
    close = replace(u1, xy_m=(u0.xy_m[0] + 0.5 * eps, u0.xy_m[1]), heading_rad=u0.heading_rad,
                    speed_mps=u0.speed_mps, altitude_m=u0.altitude_m + 10 * eps, fixed_controls=())
    w2 = replace(w, uavs=(u0, close), buildings=())
    straight = np.array([[[u.speed_mps, 0.0]] for u in w2.uavs])
    # 3-D apart by 10 eps, horizontally by eps/2: the horizontal reading refuses the plan
    assert evaluate(w2, straight).violations["(7) separation"][0] > 0
