r"""A window transcribed natively in CasADi, with its sight pattern as data: its objective under
either integration rule (:func:`objective_function`, on the MX graph), the smooth piece of the
MINLP around one plan (:func:`piece`, on the SX graph), and the polish that solves it with Ipopt.

The piece
---------
Fix what is discrete about a plan :math:`\bar u` — which measurements count (ψ of (10), at every
measurement time of the window's integration rule) and, for every building, a face whose outer
side holds what must stay outside it — and the window is a smooth NLP in the controls:

- kinematics (2)–(4): the exact arcs, :math:`P_{k+1} = P_k + S\Delta t\,\mathrm{sinc}(\delta/2)
  (\cos, \sin)(\theta_k + \delta/2)`, and at a fraction f of a step the same with
  :math:`f\Delta t, f\delta`;
- the measurement information :math:`R^{-1}` of every counted measurement at its geometry
  (:func:`minlp_track.world.sensing.covariance_entries`, the evaluator's arithmetic), fused (10);
- the covariances under the window's rule: the discrete one in the evaluator's Woodbury form, or
  the Kalman–Bucy equation (13)–(14) over each sub-interval by CasADi's own collocation
  integrator (Radau, :data:`KB_POINTS` points on :data:`KB_ELEMENTS` elements per
  sub-interval; :func:`objective_function`). The piece Ipopt solves uses the discrete rule: under
  the continuous rule, a window's discrete twin is polished and the evaluator judges its plan
  under the continuous rule — the collocated piece (the integrator's inner Newton, or direct
  collocation with the states as variables) was measured 10–50 times slower, and Ipopt stopped
  in its step computation on the stiff sub-intervals where a target is seen;
- objective (1);
- constraints that keep the fixed pattern true: the UAV's end of each counted measurement's
  segment stays on the positive side of a plane that separates the segment from each building at
  the plan (a linear programme; the target's end is data, so the whole segment stays clear of the
  convex prism), within radar range and, for a neighbour, within the planning UAV's comms radius;
  every chord end of the arc check (or every sample, without it) outside a face of every
  building it cannot fly over, grown by the arc margin (then the whole chord misses the grown
  building); the terminal loiter circle on its clear side outside a face of each such building
  and inside the area; separation (7) and the area of operations at the samples; speeds and
  heading changes within (5)–(6); fixed controls pinned.

Every point of the piece is a plan whose true objective is at most the piece's (a measurement
the pattern leaves out can only add information, and the ones it keeps stay valid), and that
satisfies every constraint of the window — up to the pieces no plane or face could fix at the
plan (counted as ``loose``) and the arc check's tolerance. So Ipopt's answer is re-checked by the
evaluator (:func:`polish`), and if the evaluator refuses it the segment back to :math:`\bar u` is
searched for the best plan it accepts; the piece is then rebuilt at the new plan, for a few
rounds.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ...estimation.tracking import F_CONT, cv_continuous_noise, cv_discrete, kalman_bucy_rhs
from ...kernels.sensing import covariance_entries
from ...problem.objective import evaluate
from ...problem.window import Window
from ...world.dynamics import arc_displacement, loiter_centres, loiter_violation
from ...world.geometry import Faces, building_faces
from ...world.sensing import radar_constants
from .deadline import silenced

#: CasADi's collocation integrator for the continuous rule: points and elements per sub-interval.
KB_POINTS = 3
KB_ELEMENTS = 4
#: Room kept from every face plane, range and comms limit (m): the pattern stays true with it.
CLEARANCE_M = 1e-3


def _sinc(u: Any) -> Any:
    import casadi as ca

    return ca.if_else(ca.fabs(u) < 1e-8, 1.0 - u * u / 6.0, ca.sin(u) / u)


def _arc(x: Any, y: Any, heading: Any, speed: Any, dheading: Any, tau_s: float, f: float) -> tuple[Any, Any]:
    """Position after the fraction ``f`` of an arc of ``tau_s`` seconds (speed S, heading change δ
    over the whole arc): the chord :math:`S f\tau\\,\\mathrm{sinc}(f\\delta/2)` at heading
    :math:`\theta + f\\delta/2` (symbolic :func:`minlp_track.kernels.dynamics.arc_offset`)."""
    import casadi as ca

    chord = speed * tau_s * f * _sinc(f * dheading / 2.0)
    mid = heading + f * dheading / 2.0
    return x + chord * ca.cos(mid), y + chord * ca.sin(mid)


@dataclass(frozen=True)
class Trajectory:
    """CasADi expressions of one plan's positions: ``at(a, k, f)`` is UAV a's ground position at
    fraction f of step k (0-based), ``heading[a][k]`` its heading at step k's start."""

    window: Window
    controls: Any  # MX (U H 2, 1)
    start: list[list[tuple[Any, Any]]]  # [a][k]: position at step k's start (k = 0..H)
    heading: list[list[Any]]
    cache: dict[tuple[int, int, float], tuple[Any, Any]] = field(default_factory=dict)

    def control(self, a: int, k: int) -> tuple[Any, Any]:
        h = self.window.horizon_steps
        i = (a * h + k) * 2
        return self.controls[i], self.controls[i + 1]

    def at(self, a: int, k: int, f: float) -> tuple[Any, Any]:
        if f == 0.0:
            return self.start[a][k]
        if f == 1.0:
            return self.start[a][k + 1]
        found = self.cache.get((a, k, f))
        if found is None:
            found = self.cache[a, k, f] = _arc(*self.start[a][k], self.heading[a][k], *self.control(a, k),
                                               self.window.dt_s, f)
        return found


def trajectory(window: Window, controls: Any) -> Trajectory:
    """The exact-arc rollout (2)–(4) of ``controls`` (MX ``(U H 2, 1)``, UAV-major, then step,
    then (S, δ)) from every UAV's start."""
    h = window.horizon_steps
    start, heading = [], []
    for a, u in enumerate(window.uavs):
        x, y, th = float(u.xy_m[0]), float(u.xy_m[1]), float(u.heading_rad)
        pos, hd = [(x, y)], [th]
        for k in range(h):
            s, d = controls[(a * h + k) * 2], controls[(a * h + k) * 2 + 1]
            x, y = _arc(x, y, th, s, d, window.dt_s, 1.0)
            th = th + d
            pos.append((x, y))
            hd.append(th)
        start.append(pos)
        heading.append(hd)
    return Trajectory(window, controls, start, heading)


def sample_time(window: Window, sample: int) -> tuple[int, float]:
    """Step and fraction of measurement time ``sample`` (0-based, :attr:`Window.sample_fractions`)."""
    n = len(window.sample_fractions)
    return sample // n, float(window.sample_fractions[sample % n])


def fused_information(window: Window, traj: Trajectory,
                      psi: NDArray[np.bool_]) -> list[list[tuple[Any, ...]]]:
    """``[sample][j]``: the fused information (10) ``(s00, s01, s11)`` of the measurements ψ
    ``(U, n_samples, J)`` counts, at their geometry (the evaluator's converted covariance)."""
    out = []
    for t in range(window.n_samples):
        k, f = sample_time(window, t)
        row = []
        for j in range(window.n_targets):
            s00: Any = 0.0
            s01: Any = 0.0
            s11: Any = 0.0
            tx, ty, tz = (float(v) for v in window.sample_xyz[j, t])
            for a, u in enumerate(window.uavs):
                if not psi[a, t, j]:
                    continue
                x, y = traj.at(a, k, f)
                rxx, rxy, ryy = covariance_entries(tx - x, ty - y, tz - u.altitude_m,
                                                   *radar_constants(u.radar))
                det = rxx * ryy - rxy * rxy
                s00, s01, s11 = s00 + ryy / det, s01 - rxy / det, s11 + rxx / det
            row.append((s00, s01, s11))
        out.append(row)
    return out


def _discrete_step(p: Any, phi: NDArray[np.float64], qd: NDArray[np.float64], s: tuple[Any, ...]) -> Any:
    """The evaluator's discrete rule over one step: prediction, then the Woodbury update."""
    import casadi as ca

    p = ca.mtimes([ca.DM(phi), p, ca.DM(phi).T]) + ca.DM(qd)
    s00, s01, s11 = s
    if all(isinstance(v, float) and v == 0.0 for v in s):
        return p
    sm = ca.vertcat(ca.horzcat(s00, s01), ca.horzcat(s01, s11))
    m = ca.DM.eye(2) + ca.mtimes(sm, p[:2, :2])
    det = m[0, 0] * m[1, 1] - m[0, 1] * m[1, 0]
    inv = ca.vertcat(ca.horzcat(m[1, 1], -m[0, 1]), ca.horzcat(-m[1, 0], m[0, 0])) / det
    g = ca.mtimes(inv, sm)
    k_gain = ca.mtimes(p[:, :2], g)
    new = p - ca.mtimes(k_gain, p[:2, :])
    return 0.5 * (new + new.T)


def _upper(p: Any) -> Any:
    import casadi as ca

    return ca.vertcat(*[p[r, c] for r in range(4) for c in range(r, 4)])


def _full(v: Any) -> Any:
    import casadi as ca

    idx = 0
    rows: list[list[Any]] = [[None] * 4 for _ in range(4)]
    for r in range(4):
        for c in range(r, 4):
            rows[r][c] = rows[c][r] = v[idx]
            idx += 1
    return ca.vertcat(*[ca.horzcat(*row) for row in rows])


def riccati_integrator(window: Window, points: int = KB_POINTS, elements: int = KB_ELEMENTS) -> Any:
    """CasADi's collocation integrator of the Riccati equation (13)–(14) over one sub-interval:
    state the 10 upper entries of Σ, parameter the information rate ``(s00, s01, s11)``."""
    import casadi as ca

    x = ca.SX.sym("sigma", 10)
    rate = ca.SX.sym("rate", 3)
    s_full = ca.SX.zeros(4, 4)
    s_full[0, 0], s_full[0, 1], s_full[1, 0], s_full[1, 1] = rate[0], rate[1], rate[1], rate[2]
    rhs = kalman_bucy_rhs(_full(x), ca.DM(cv_continuous_noise(window.process_noise_psd)), s_full,
                          ca.DM(F_CONT))
    h = window.dt_s / window.integration_subintervals
    return ca.integrator("kalman_bucy", "collocation", {"x": x, "p": rate, "ode": _upper(rhs)}, 0.0, h,
                         {"number_of_finite_elements": elements, "interpolation_order": points,
                          "collocation_scheme": "radau"})


def covariances(window: Window, info: list[list[tuple[Any, ...]]]) -> list[list[Any]]:
    """``[k][j]``: Σ at step k's end (4 × 4) under the window's integration rule: the discrete one
    in the evaluator's Woodbury form; the continuous one over each sub-interval by
    :func:`riccati_integrator` (MX), a sub-interval without information by the exact prediction."""
    import casadi as ca

    phi, qd = window.transition
    n = len(window.sample_fractions)
    phi_h, qd_h = cv_discrete(window.dt_s / n, window.process_noise_psd)
    flow = riccati_integrator(window) if window.continuous else None
    out: list[list[Any]] = [[None] * window.n_targets for _ in range(window.horizon_steps)]
    for j in range(window.n_targets):
        p: Any = ca.DM(np.asarray(window.track_cov[j], dtype=float))
        for k in range(window.horizon_steps):
            if flow is None:
                p = _discrete_step(p, phi, qd, info[k][j])
                out[k][j] = p
                continue
            for i in range(n):
                s = info[k * n + i][j]
                if all(isinstance(v, float) and v == 0.0 for v in s):
                    p = _discrete_step(p, phi_h, qd_h, s)
                else:
                    p = _full(flow(x0=_upper(p), p=ca.vertcat(*[v / window.dt_s for v in s]))["xf"])
            out[k][j] = p
    return out


def objective(window: Window, traj: Trajectory, psi: NDArray[np.bool_]) -> Any:
    """Objective (1) of the piece (MX): :math:`\\sum_k \\sum_j \\Delta t\\,\\gamma_{jk}|\\Sigma_{jk}|`."""
    cov = covariances(window, fused_information(window, traj, psi))
    total: Any = 0.0
    full = window.determinant == "full"
    import casadi as ca

    for k in range(window.horizon_steps):
        for j in range(window.n_targets):
            c = cov[k][j]
            d = ca.det(c) if full else c[0, 0] * c[1, 1] - c[0, 1] * c[1, 0]
            total = total + window.dt_s * float(window.gamma[j, k]) * d
    return total


def objective_function(window: Window, psi: NDArray[np.bool_]) -> Any:  # MX: the integrator
    """``f(controls (U H 2,)) -> objective`` of the piece with pattern ψ, as a CasADi Function:
    at a plan whose own ψ this is, the evaluator's objective (tested)."""
    import casadi as ca

    c = ca.MX.sym("controls", window.n_controls)
    return ca.Function("objective", [c], [objective(window, trajectory(window, c), psi)])


# --- the piece's constraints -------------------------------------------------------------------


def _face_rows(faces: Faces, building: int) -> range:
    return range(int(faces.start[building]), int(faces.start[building + 1]))


def _best_face(faces: Faces, building: int, points: NDArray[np.float64], room: float = 0.0) -> int | None:
    """The face of ``building`` whose outer side holds all of ``points (n, 3)`` with the most room,
    more than ``room`` (None: no single face does)."""
    best = None
    for f in _face_rows(faces, building):
        side = float(np.min(points @ faces.normal[f] + faces.offset[f]))
        if side > room:
            best, room = f, side
    return best


def _vertices(faces: Faces, building: int) -> NDArray[np.float64]:
    """The corners ``(m, 3)`` of a (grown) building: its faces' edges' starts."""
    rows = _face_rows(faces, building)
    return np.unique(np.concatenate([faces.edge_a[f][faces.edge_mask[f]] for f in rows]), axis=0)


def _separating_plane(corners: NDArray[np.float64], points: NDArray[np.float64]
                      ) -> tuple[NDArray[np.float64], float] | None:
    """A plane ``n·p + d = 0`` (unit n) with the convex hull of ``corners`` strictly on its negative
    side and ``points`` on its positive side, with the most room (a linear programme); None if
    they are not separable."""
    from scipy.optimize import linprog

    # variables (n, d, t): maximise t; n·v + d + t <= 0, -(n·e + d) + t <= 0, -1 <= n <= 1, t <= 1
    a_ub = np.vstack([np.hstack([corners, np.ones((len(corners), 1)), np.ones((len(corners), 1))]),
                      np.hstack([-points, -np.ones((len(points), 1)), np.ones((len(points), 1))])])
    res = linprog(np.array([0, 0, 0, 0, -1.0]), A_ub=a_ub, b_ub=np.zeros(len(a_ub)),
                  bounds=[(-1, 1)] * 3 + [(None, None), (None, 1.0)], method="highs")
    if res.status != 0 or res.x[4] <= 1e-9:
        return None
    n, d = res.x[:3], float(res.x[3])
    norm = float(np.linalg.norm(n))
    return n / norm, d / norm


def _sight_constraints(window: Window, traj: Trajectory, psi: NDArray[np.bool_], xy: NDArray[np.float64],
                       rows: list[Any]) -> int:
    """Keep every counted measurement valid: the UAV's end of its segment on the outer side of a
    plane separating the segment from each building (:func:`_separating_plane`; the target's end
    is data), within range and comms. Returns how many segments no plane separates (left to the
    evaluator's re-check)."""
    faces = building_faces(window.buildings, window.los_margin_m)
    lead_alt = window.uavs[0].altitude_m
    loose = 0
    for a, t, j in zip(*np.nonzero(psi), strict=True):
        k, f = sample_time(window, int(t))
        x, y = traj.at(int(a), k, f)
        u = window.uavs[int(a)]
        tgt = np.asarray(window.sample_xyz[j, t], dtype=float)
        here = np.array([*xy[a, t], u.altitude_m])
        for b in range(len(window.buildings)):
            ends = np.stack([here, tgt])
            face = _best_face(faces, b, ends)
            plane = ((faces.normal[face], float(faces.offset[face])) if face is not None
                     else _separating_plane(_vertices(faces, b), ends))
            if plane is None:  # a counted measurement the building blocks: the sight test's margin
                loose += 1
                continue
            n, off = plane
            rows.append(n[0] * x + n[1] * y + n[2] * u.altitude_m + off - CLEARANCE_M)
        if u.radar.range_max_m is not None:
            rows.append((u.radar.range_max_m - CLEARANCE_M) ** 2
                        - ((tgt[0] - x) ** 2 + (tgt[1] - y) ** 2 + (tgt[2] - u.altitude_m) ** 2))
        if a > 0 and window.comm_limited:
            x0, y0 = traj.at(0, k, f)
            rows.append((window.uavs[0].comm_radius_m - CLEARANCE_M) ** 2
                        - ((x - x0) ** 2 + (y - y0) ** 2 + (u.altitude_m - lead_alt) ** 2))
    return loose


def _avoidance_constraints(window: Window, traj: Trajectory, plan: NDArray[np.float64], ev: Any,
                           rows: list[Any]) -> int:
    """Every chord end of the arc check (every sample, without it) outside a face of each building
    the UAV cannot fly over, grown by the arc margin. Returns the chords with no such face."""
    chords = window.arc_substeps
    margin = window.arc_margin_m if chords > 0 else 0.0
    faces = building_faces(window.buildings, margin)
    fractions = [i / chords for i in range(1, chords + 1)] if chords > 0 else [1.0]
    loose = 0
    for a, u in enumerate(window.uavs):
        for b, bld in enumerate(window.buildings):
            if bld.height_m + margin <= u.altitude_m:
                continue
            for k in range(window.horizon_steps):
                ends = [(0.0, ev.xy[0, a, k])] if chords > 0 else []
                ends += [(f, _arc_point(window, plan, ev, a, k, f)) for f in fractions]
                pts = np.array([[*p, u.altitude_m] for _, p in ends])
                face = _best_face(faces, b, pts)
                if face is None:
                    loose += 1
                    continue
                n = faces.normal[face]
                for f, _ in ends:
                    if f == 0.0 and k == 0:
                        continue  # the start is data
                    x, y = traj.at(a, k, f)
                    rows.append(n[0] * x + n[1] * y + n[2] * u.altitude_m + faces.offset[face] - CLEARANCE_M)
    return loose


def _arc_point(window: Window, plan: NDArray[np.float64], ev: Any, a: int, k: int,
               f: float) -> NDArray[np.float64]:
    """UAV a's position at fraction f of step k of ``plan`` (``ev`` its evaluation)."""
    s, d = plan[a, k]
    return np.asarray(ev.xy[0, a, k]) + arc_displacement(ev.heading[0, a, k], s, d, window.dt_s, f)


def _loiter_constraints(window: Window, traj: Trajectory, ev: Any, rows: list[Any]) -> int:
    """With ``window.terminal_loiter``: the loiter circle (:func:`minlp_track.world.dynamics.loiter_centres`)
    on the side that is clear at the plan (``ev``, its evaluation) stays clear — its centre at
    least its radius outside a face of every building it cannot fly over (grown by the arc
    margin), and inside the area.
    Returns the UAVs with no clear side or no such face."""
    import casadi as ca

    if not window.terminal_loiter:
        return 0
    h, margin = window.horizon_steps, window.arc_margin_m
    faces = building_faces(window.buildings, margin)
    loose = 0
    for a, u in enumerate(window.uavs):
        end, th = ev.xy[0, a, h], ev.heading[0, a, h]
        sides = loiter_violation(window.buildings, window.area_m, end, th, u.altitude_m, u.speed_min_mps,
                                 u.heading_change_max_rad, window.dt_s, margin, per_direction=True)
        if sides.min() > 1e-9:
            loose += 1
            continue
        side = 0 if sides[0] <= sides[1] else 1  # left, right
        centres, radius = loiter_centres(end, th, u.speed_min_mps, u.heading_change_max_rad, window.dt_s)
        rho, sign = float(radius), 1.0 - 2.0 * side
        (x, y), t = traj.start[a][h], traj.heading[a][h]
        cx, cy = x - sign * rho * ca.sin(t), y + sign * rho * ca.cos(t)  # the same centre, symbolic
        here = np.array([*centres[side], u.altitude_m])
        for b, bld in enumerate(window.buildings):
            if bld.height_m + margin <= u.altitude_m:
                continue
            face = _best_face(faces, b, here[None], room=rho)
            if face is None:
                loose += 1
                continue
            n = faces.normal[face]
            rows.append(n[0] * cx + n[1] * cy + n[2] * u.altitude_m + faces.offset[face] - rho - CLEARANCE_M)
        if window.area_m is not None:
            (x0, y0), (x1, y1) = window.area_m
            rows += [cx - (x0 + rho), (x1 - rho) - cx, cy - (y0 + rho), (y1 - rho) - cy]
    return loose


def _team_constraints(window: Window, traj: Trajectory, rows: list[Any]) -> None:
    """Separation (7) and the area of operations at the samples."""
    for k in range(1, window.horizon_steps + 1):
        pts = [traj.start[a][k] for a in range(window.n_uavs)]
        for a in range(window.n_uavs):
            for b in range(a + 1, window.n_uavs):
                rows.append((pts[a][0] - pts[b][0]) ** 2 + (pts[a][1] - pts[b][1]) ** 2
                            - (window.separation_min_m + CLEARANCE_M) ** 2)
            if window.area_m is not None:
                (x0, y0), (x1, y1) = window.area_m
                rows += [pts[a][0] - x0, x1 - pts[a][0], pts[a][1] - y0, y1 - pts[a][1]]


# --- the polish -----------------------------------------------------------------------------


@dataclass(frozen=True)
class PolishResult:
    """What :func:`polish` did: the plan it returns (the evaluator's verdict on it), Ipopt's
    status word, whether the evaluator accepted Ipopt's point itself (else a point back along
    the segment to the start plan, or the start plan), and the pattern's loose pieces."""

    controls: NDArray[np.float64]
    objective: float
    start_objective: float
    ipopt_status: str
    accepted: str  # "ipopt", "backtracked", "start"
    iterations: int
    loose_segments: int
    wall_s: float


class NlpBuilder:
    """An NLP on CasADi's SX graph, built piece by piece: decision variables with initial values
    and bounds, equalities and inequalities (``g >= 0``), the objective; :meth:`solver` makes the
    ``nlpsol``. (``casadi.Opti`` does the same on MX; SX keeps the derivatives of this many small
    scalar operations fast.)"""

    def __init__(self) -> None:
        self.x: list[Any] = []
        self.x0: list[float] = []
        self.lbx: list[float] = []
        self.ubx: list[float] = []
        self.g: list[Any] = []
        self.lbg: list[float] = []
        self.ubg: list[float] = []
        self.f: Any = 0.0

    def variable(self, n: int, init: Any, lo: Any = -math.inf, hi: Any = math.inf) -> Any:
        import casadi as ca

        v = ca.SX.sym(f"v{len(self.x)}", n)
        self.x.append(v)
        self.x0 += [float(a) for a in np.broadcast_to(np.asarray(init, dtype=float), (n,))]
        self.lbx += [float(a) for a in np.broadcast_to(np.asarray(lo, dtype=float), (n,))]
        self.ubx += [float(a) for a in np.broadcast_to(np.asarray(hi, dtype=float), (n,))]
        return v

    def equal(self, expr: Any) -> None:
        self.g.append(expr)
        n = int(expr.numel()) if hasattr(expr, "numel") else 1
        self.lbg += [0.0] * n
        self.ubg += [0.0] * n

    def geq(self, rows: list[Any]) -> None:
        for expr in rows:
            self.g.append(expr)
            self.lbg.append(0.0)
            self.ubg.append(math.inf)

    def solver(self, options: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
        """The ``nlpsol`` and its inputs."""
        import casadi as ca

        prob = {"x": ca.vertcat(*self.x), "f": self.f, "g": ca.vertcat(*self.g) if self.g else ca.SX(0, 1)}
        return (ca.nlpsol("polish", "ipopt", prob, options),
                {"x0": self.x0, "lbx": self.lbx, "ubx": self.ubx, "lbg": self.lbg, "ubg": self.ubg})


def piece(window: Window, plan: NDArray[np.float64]) -> tuple[NlpBuilder, int]:
    """The smooth piece around ``plan`` as an NLP on the SX graph whose variables are the controls:
    ``(nlp, loose)`` (module docstring; ``loose`` counts the segments and chords that have no
    plane or face to keep). Of a discrete-rule window (:func:`polish` gives a continuous-rule
    window's discrete twin)."""
    if window.continuous:
        raise ValueError("piece: the SX piece is of the discrete rule (polish uses the window's "
                         "discrete twin)")
    nlp = NlpBuilder()
    lo, hi = window.control_bounds()
    c = nlp.variable(window.n_controls, np.asarray(plan, dtype=float).reshape(-1), lo.reshape(-1),
                     hi.reshape(-1))
    traj = trajectory(window, c)
    ev = evaluate(window, plan)  # its sight, positions and headings (measurement times: the steps' ends)
    psi = ev.psi[0]
    nlp.f = objective(window, traj, psi)
    rows: list[Any] = []  # each >= 0
    loose = _sight_constraints(window, traj, psi, ev.xy[0, :, 1:], rows)
    loose += _avoidance_constraints(window, traj, plan, ev, rows)
    loose += _loiter_constraints(window, traj, ev, rows)
    _team_constraints(window, traj, rows)
    nlp.geq(rows)
    return nlp, loose


def _sample_sight(window: Window, plan: NDArray[np.float64]) -> NDArray[np.bool_]:
    """ψ ``(U, n_samples, J)`` of ``plan`` at the window's measurement times (the evaluator's, on
    the sampling window)."""
    return np.asarray(evaluate(window.sampling_window(), window.sampling_plan(plan)).psi[0])


def polish(window: Window, plan: NDArray[np.float64], max_iterations: int = 200,
           time_limit_s: float = 10.0, rounds: int = 3) -> PolishResult:
    """Ipopt (CasADi's exact derivatives) on the piece around ``plan``, re-checked by the evaluator:
    its point if the evaluator accepts it and it is better; else the best accepted point of
    ``plan + α (point − plan)``, α = 1/2, 1/4, …, 1/64; else ``plan`` itself. Repeated from the new
    plan (a new piece) for up to ``rounds`` rounds while it improves, within ``time_limit_s`` in
    all."""
    t0 = time.perf_counter()
    plan = np.asarray(plan, dtype=float)
    start = current = float(evaluate(window, plan).objective[0])
    word, accepted, iters, loose = "not run", "start", 0, 0
    for _ in range(rounds):
        left = time_limit_s - (time.perf_counter() - t0)
        if left <= 0:
            break
        step = _polish_once(window, plan, current, max_iterations, left)
        word, iters, loose = step.ipopt_status, iters + step.iterations, step.loose_segments
        if step.accepted == "start" or step.objective >= current * (1 - 1e-12):
            break
        plan, current, accepted = step.controls, step.objective, (
            step.accepted if accepted in ("start", step.accepted) else "backtracked")
    return PolishResult(plan, current, start, word, accepted, iters, loose, time.perf_counter() - t0)


def _polish_once(window: Window, plan: NDArray[np.float64], start: float, max_iterations: int,
                 time_limit_s: float) -> PolishResult:
    """One round of :func:`polish`."""
    t0 = time.perf_counter()
    twin = replace(window, integration="discrete") if window.continuous else window
    nlp, loose = piece(twin, plan)
    solver, inputs = nlp.solver({"print_time": 0, "ipopt.print_level": 0, "ipopt.sb": "yes",
                                 "ipopt.option_file_name": "",  # a stray ./ipopt.opt is not read
                                 "ipopt.max_iter": int(max_iterations), "ipopt.tol": 1e-9,
                                 "ipopt.max_wall_time": max(0.1, time_limit_s - (time.perf_counter() - t0))})
    with silenced(1):  # Ipopt prints from C++ whatever its print level
        sol = solver(**inputs)
    point = np.asarray(sol["x"], dtype=float).ravel()[:window.n_controls]
    stats = solver.stats()
    word = str(stats.get("return_status", "?"))
    iters = int(stats.get("iter_count", 0))
    lo, hi = window.control_bounds()
    point = np.clip(point.reshape(plan.shape), lo, hi)
    alphas = np.array([1.0, 0.5, 0.25, 0.125, 0.0625, 0.03125, 0.015625])
    cand = plan[None] + alphas[:, None, None, None] * (point - plan)[None]
    ev = evaluate(window, cand)
    ok = ev.feasible & (ev.objective < start)
    if ok.any():
        i = int(np.argmin(np.where(ok, ev.objective, np.inf)))
        how = "ipopt" if i == 0 else "backtracked"
        return PolishResult(cand[i], float(ev.objective[i]), start, word, how,
                            iters, loose, time.perf_counter() - t0)
    return PolishResult(plan, start, start, word, "start", iters, loose, time.perf_counter() - t0)


__all__ = ["KB_ELEMENTS", "KB_POINTS", "NlpBuilder", "PolishResult", "Trajectory", "covariances",
           "fused_information", "objective", "objective_function", "piece", "polish", "riccati_integrator",
           "sample_time", "trajectory"]
