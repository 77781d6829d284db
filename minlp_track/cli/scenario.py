"""``minlp-track scenario``: summarise a scenario and draw it (the paper's Fig. 2)."""

from __future__ import annotations

import argparse
import math

import numpy as np

from ..world.entities import Scenario
from .options import Commands, add_scenario
from .outputs import PICTURE_SUFFIXES, distinct_paths, output_path, read_scenario, writes_outputs


def add_parser(sub: Commands) -> None:
    p = sub.add_parser("scenario", help="summarise a scenario and draw it (the paper's Fig. 2)")
    add_scenario(p)
    p.add_argument("--plot", metavar="FILE.png", help="write the scenario picture here")
    p.set_defaults(func=run)


@writes_outputs
def run(args: argparse.Namespace) -> int:
    distinct_paths({"--scenario": args.scenario}, {"--plot": args.plot})
    sc = read_scenario(args.scenario)
    plot = output_path(args.plot, "--plot", PICTURE_SUFFIXES) if args.plot is not None else None
    print(scenario_summary(sc))
    if plot is not None:
        from ..plots.loop import save_scenario_plot
        from ..world.dynamics import initial_uav_states

        fixed = all(u.has_fixed_start for u in sc.uavs)
        save_scenario_plot(sc, plot, initial_uav_states(sc, len(sc.uavs)) if fixed else None)
        print(f"wrote {plot}")
    return 0


def scenario_summary(sc: Scenario) -> str:
    """A human-readable summary of a scenario."""
    (x0, y0), (x1, y1) = sc.world.extent_m
    lines = [
        f"scenario   {sc.name}",
        f"           {sc.description}" if sc.description else "",
        f"world      x {x0:g}..{x1:g} m, y {y0:g}..{y1:g} m",
        f"time       dt {sc.time.dt_s:g} s, horizon H = {sc.time.horizon_steps} steps, "
        f"run {sc.time.run_steps} steps",
        f"buildings  {len(sc.buildings)} convex prisms, heights "
        f"{min(b.height_m for b in sc.buildings):g}..{max(b.height_m for b in sc.buildings):g} m"
        if sc.buildings else "buildings  none",
        f"targets    {len(sc.targets)}, speed limits {sc.target_limits.speed_min_mps:g}.."
        f"{sc.target_limits.speed_max_mps:g} m/s",
        *_target_lines(sc),
        f"uavs       {len(sc.uavs)}, separation eps1 {sc.team.separation_min_m:g} m",
        *_uav_lines(sc),
        f"importance {len(sc.importance.means_m)} Gaussians, sigma {sc.importance.sigma_m:g} m, "
        f"form {sc.importance.form}",
        f"tracking   CV model q = {sc.tracking.process_noise_psd:g} m^2/s^3, new-track velocity sd "
        f"{sc.tracking.initial_velocity_std_mps:g} m/s, drop after {sc.tracking.drop_after_steps} "
        f"steps, |Sigma| of {sc.tracking.determinant}, fusion {sc.tracking.fusion}",
    ]
    return "\n".join(line for line in lines if line)


def _target_lines(sc: Scenario) -> list[str]:
    """One line per target: its waypoints, path length, speeds and start."""
    lines = []
    for t in sc.targets:
        pts = np.asarray(t.waypoints_m)
        length = float(np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)))
        speeds = ", ".join(f"{v:g}" for v in t.speed_mps)
        lines.append(f"  {t.name:<6} {len(pts)} waypoints, {length:7.1f} m, speed {speeds} m/s"
                     f"{' (loop)' if t.loop else ''}, start ({pts[0, 0]:g}, {pts[0, 1]:g})")
    return lines


def _uav_lines(sc: Scenario) -> list[str]:
    """One line per UAV: its limits, radar and start (fixed, or drawn from the seed)."""
    from ..world.dynamics import initial_uav_states

    fixed = all(u.has_fixed_start for u in sc.uavs)
    starts = initial_uav_states(sc, len(sc.uavs)) if fixed else None
    lines = []
    for k, u in enumerate(sc.uavs):
        start = (f"start ({starts[k].xy_m[0]:g}, {starts[k].xy_m[1]:g}) "
                 f"heading {math.degrees(starts[k].heading_rad):g} deg" if starts else "random start")
        rng = "unlimited" if u.radar.range_max_m is None else f"{u.radar.range_max_m:g} m"
        lines.append(
            f"  {u.name:<6} speed {u.speed_min_mps:g}..{u.speed_max_mps:g} m/s, turn <= "
            f"{u.heading_change_max_deg:g} deg/step, alt {u.altitude_m:g} m, comms {u.comm_radius_m:g} m, "
            f"radar sd ({u.radar.range_std_m:g} m, {u.radar.azimuth_std_deg:g} deg, "
            f"{u.radar.elevation_std_deg:g} deg), range {rng}, {start}")
    return lines
