r"""The literal Pyomo transcription of problem (1)–(30) for one :class:`~minlp_track.problem.window.Window`.

Every constraint family is a Pyomo component named by its equation number (``c03_x``,
``c08_face``, ``c15``, …) so that a reader can check it against the paper. The model reproduces
the window's evaluator (:mod:`minlp_track.problem.objective`) at fixed controls — a test — with these
transcription choices, each stated where the paper is silent:

Kinematics (2)–(6)
    Exact arcs, as the evaluator: :math:`x_{k+1} = x_k + S_k\Delta t\,\mathrm{sinc}(\delta_k/2)
    \cos(\theta_k + \delta_k/2)`. ``sinc`` is its Taylor polynomial to :math:`u^6` (error below
    :math:`u^8/9! < 2\cdot10^{-10}` for :math:`|u| \le 15°`). Heading unwrapped unless
    ``heading="literal"`` (then (28) :math:`\theta \in [-\pi, \pi]` is imposed as printed).
Buildings (8)–(9)
    :math:`\nu_{h\ell}\cdot P + d_{h\ell} \ge -\mu_{h\ell}M_{h\ell}`, :math:`\sum_\ell \mu_{h\ell}
    \le |\text{faces}| - 1`, with :math:`M_{h\ell}` the largest violation over the position's
    reachable box (not one huge constant). Samples only, as in the paper.
Line of sight (15)–(25)
    With our edge orientation (counter-clockwise seen from outside) and the sight line directed
    from UAV to target, the line *enters* a face exactly when all side products of its edges are
    :math:`\le 0` (the paper does not fix the orientation; a convex building is entered through
    some face whenever the line meets it, so one sign pattern suffices). So (15)–(16) are written
    for :math:`g = -G`: :math:`\bar\varphi = 1 \Rightarrow g \ge 0`, :math:`\bar\varphi = 0
    \Rightarrow g \le -\varepsilon` — *closed* faces, so a sight line through an edge is blocked
    and cannot be exploited. :math:`G` is affine in the UAV position (the target's predicted
    position is data): :math:`G(p) = (t\times(b-a) - a\times b)\cdot p + t\cdot(a\times b)`.
    ``los="segment"`` (the simulator's and evaluator's default) adds :math:`\omega = 1
    \Leftrightarrow` the UAV is on the outer side of the face's plane and drops faces whose plane
    the target is not strictly inside of (the entry would lie beyond the target): exact for
    segments. ``los="line"`` is the literal infinite-line test.
Fusion and covariances (10)–(14)
    The evaluator's integration rule (the exact discrete equivalent): per target and step
    :math:`\Sigma^- = \Phi\Sigma^+_{k-1}\Phi^\top + Q_d` (linear), :math:`\Sigma^- Y^- = I`,
    :math:`Y^+ = Y^- + H^\top\big(\sum_u \psi_u R_u^{-1}\big)H`, :math:`\Sigma^+ Y^+ = I`
    (bilinear), with :math:`R_u` the rational measurement covariance of
    :func:`minlp_track.world.sensing.ground_covariance_entries`. Each symmetric matrix is written once:
    its upper triangle is the variable and each matrix relation is written for its ten upper
    entries only (the independent ones: the continuous part is as many equations as unknowns once
    the controls are fixed, so SCIP's sub-NLPs are square). Bounds that are valid by construction:
    :math:`\Sigma^\pm \preceq` the no-information covariances and :math:`Y^- \preceq Q_d^{-1}`.
Objective (1)
    :math:`\sum_k\sum_j \Delta t\,\gamma_{jk}\,(\Sigma^+_{xx}\Sigma^+_{yy} - (\Sigma^+_{xy})^2)`.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import pyomo.environ as pyo

from ...core.constants import RHO2_FLOOR_M2
from ...problem.objective import Evaluation, no_information_objective, propagate
from ...problem.window import Window
from ...world.geometry import Faces, building_faces, plucker
from ...world.sensing import expected_ground_covariance, ground_covariance_from_parts, radar_constants

EPS_SIDE = 1e-6  # strictness of (16), relative to each side product's coefficient norm
SINC_COEFFS = (1.0, -1.0 / 6.0, 1.0 / 120.0, -1.0 / 5040.0)  # sinc(u) = Σ c_i u^(2i)


def sinc_poly(u: Any) -> Any:
    """Taylor polynomial of sin(u)/u to u⁶ (works on floats and on model expressions)."""
    u2 = u * u
    return SINC_COEFFS[0] + u2 * (SINC_COEFFS[1] + u2 * (SINC_COEFFS[2] + u2 * SINC_COEFFS[3]))


@dataclass(frozen=True)
class FormulationOptions:
    """How the window is transcribed (see the module docstring)."""

    los: Literal["segment", "line"] = "segment"
    heading: Literal["unwrapped", "literal"] = "unwrapped"
    tight: bool = False  # add the valid tightenings of tighten() (same optimum)
    #: ``"inverse"``: the update as bilinear inverse equations (Σ⁻Y⁻ = I, Σ⁺Y⁺ = I; the literal
    #: form, no division); ``"explicit"``: Σ⁺ as an explicit rational expression of Σ⁻ and the fused
    #: information through one 2 × 2 division per target and step (:func:`_explicit_update`).
    covariance: Literal["inverse", "explicit"] = "inverse"
    #: The continuous rule's collocation (windows with ``integration = "kalman-bucy"``): the
    #: Riccati ODE (13)–(14) of each step on ``collocation_elements`` finite elements of
    #: ``collocation_points`` Radau points each (``pyomo.dae``, ``LAGRANGE-RADAU``).
    collocation_points: int = 3
    collocation_elements: int = 1

    def __post_init__(self) -> None:
        for name in ("collocation_points", "collocation_elements"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or not 1 <= v <= 10:
                raise ValueError(f"FormulationOptions.{name}: {v!r}, expected an integer in [1, 10]")
        for name, allowed in (("los", ("segment", "line")), ("heading", ("unwrapped", "literal")),
                              ("covariance", ("inverse", "explicit"))):
            if getattr(self, name) not in allowed:
                raise ValueError(f"FormulationOptions.{name}: {getattr(self, name)!r}, expected one of "
                                 f"{', '.join(allowed)}")


def _reachable_boxes(window: Window) -> np.ndarray:
    """``(U, H+1, 2, 2)``: per UAV and sample, [[x_lo, x_hi], [y_lo, y_hi]] it can reach."""
    out = np.empty((window.n_uavs, window.horizon_steps + 1, 2, 2))
    for a, u in enumerate(window.uavs):
        for k in range(window.horizon_steps + 1):
            reach = u.speed_max_mps * window.dt_s * k
            out[a, k, 0] = (u.xy_m[0] - reach, u.xy_m[0] + reach)
            out[a, k, 1] = (u.xy_m[1] - reach, u.xy_m[1] + reach)
    return out


def _affine_range(coef: np.ndarray, const: float, box: np.ndarray, z: float) -> tuple[float, float]:
    """Min and max of ``coef·(x, y, z) + const`` over the box × {z}."""
    lo = const + coef[2] * z + sum(min(coef[i] * box[i, 0], coef[i] * box[i, 1]) for i in range(2))
    hi = const + coef[2] * z + sum(max(coef[i] * box[i, 0], coef[i] * box[i, 1]) for i in range(2))
    return float(lo), float(hi)


def unsupported_reason(window: Window) -> str | None:
    """Why :func:`build_model` does not take ``window`` (None: it does): it transcribes the
    discrete rule, and the continuous one with the information of each step's end held over the
    step (``integration_subintervals = 1``) — more sub-intervals would need the line of sight at
    every sub-interval's end as binaries of their own."""
    if window.continuous and window.integration_subintervals != 1:
        return ("the exact formulations transcribe the Kalman-Bucy rule with integration_subintervals = 1 "
                "(the information of each step's end held over the step); this window has "
                f"{window.integration_subintervals}")
    return None


def build_model(window: Window, options: FormulationOptions | None = None) -> pyo.ConcreteModel:
    """The literal MINLP of ``window`` as a Pyomo model (components named by equation number).

    The constraint groups are added in a fixed order (the order of the exported ``.nl`` file):
    kinematics (2)–(6), separation (7), buildings (8)–(9), line of sight (15)–(25), comms,
    measurement selection (10), covariances (10)–(14), objective (1); then, if
    ``options.tight``, the tightenings of :func:`tighten`.
    """
    reason = unsupported_reason(window)
    if reason is not None:
        raise ValueError(reason)
    opt = options or FormulationOptions()
    m = pyo.ConcreteModel(name=f"minlp-track window step {window.step} ({window.uavs[0].name})")
    n_h = window.horizon_steps
    m.U = pyo.RangeSet(0, window.n_uavs - 1)
    m.K = pyo.RangeSet(0, n_h - 1)  # controls
    m.T = pyo.RangeSet(0, n_h)  # samples
    m.T1 = pyo.RangeSet(1, n_h)
    m.J = pyo.RangeSet(0, window.n_targets - 1)
    boxes = _reachable_boxes(window)
    _kinematics_2_6(m, window, opt, boxes)
    _separation_7(m, window)
    _buildings_8_9(m, window, boxes)
    _line_of_sight_15_25(m, window, opt, boxes)
    _comms(m, window, boxes)
    _selection_10(m, window, boxes)
    if window.continuous:
        _kalman_bucy_block(m, window, opt)
    elif opt.covariance == "explicit":
        _explicit_covariance_block(m, window)
    else:
        _covariance_block(m, window)
    _objective_1(m, window)
    m.no_information_objective = no_information_objective(window)
    if opt.tight:
        tighten(m, window)
    return m


def _kinematics_2_6(m: pyo.ConcreteModel, window: Window, opt: FormulationOptions,
                    boxes: np.ndarray) -> None:
    """Controls and kinematics (2)–(6), (26)–(28): ``S``, ``delta``, ``x``, ``y``, ``theta``, the
    initial state ``c02`` and the exact-arc steps ``c03_x``, ``c04_y``, ``c05_heading``."""
    lo, hi = window.control_bounds()
    dt = window.dt_s
    m.S = pyo.Var(m.U, m.K, bounds=lambda _, a, k: (lo[a, k, 0], hi[a, k, 0]))  # (6), (27)
    m.delta = pyo.Var(m.U, m.K, bounds=lambda _, a, k: (lo[a, k, 1], hi[a, k, 1]))  # (5)
    m.x = pyo.Var(m.U, m.T, bounds=lambda _, a, k: tuple(boxes[a, k, 0]))
    m.y = pyo.Var(m.U, m.T, bounds=lambda _, a, k: tuple(boxes[a, k, 1]))
    theta_bounds = ((lambda _, a, k: (-math.pi, math.pi)) if opt.heading == "literal" else None)
    m.theta = pyo.Var(m.U, m.T, bounds=theta_bounds)  # (28) only in the literal heading form
    uav = window.uavs
    m.c02 = pyo.ConstraintList()  # (2): the window's initial state
    for a in m.U:
        m.c02.add(m.x[a, 0] == uav[a].xy_m[0])
        m.c02.add(m.y[a, 0] == uav[a].xy_m[1])
        if opt.heading == "literal":
            wrapped = math.atan2(math.sin(uav[a].heading_rad), math.cos(uav[a].heading_rad))
            m.c02.add(m.theta[a, 0] == wrapped)
        else:
            m.c02.add(m.theta[a, 0] == uav[a].heading_rad)

    def chord(mdl: Any, a: int, k: int) -> Any:
        return mdl.S[a, k] * dt * sinc_poly(mdl.delta[a, k] / 2)

    m.c03_x = pyo.Constraint(m.U, m.K, rule=lambda mdl, a, k: mdl.x[a, k + 1] == mdl.x[a, k] + chord(
        mdl, a, k) * pyo.cos(mdl.theta[a, k] + mdl.delta[a, k] / 2))
    m.c04_y = pyo.Constraint(m.U, m.K, rule=lambda mdl, a, k: mdl.y[a, k + 1] == mdl.y[a, k] + chord(
        mdl, a, k) * pyo.sin(mdl.theta[a, k] + mdl.delta[a, k] / 2))
    m.c05_heading = pyo.Constraint(m.U, m.K, rule=lambda mdl, a, k:
                                   mdl.theta[a, k + 1] == mdl.theta[a, k] + mdl.delta[a, k])


def _separation_7(m: pyo.ConcreteModel, window: Window) -> None:
    """Separation (7) between every pair of window UAVs at every sample: ``c07_separation``."""
    n_u, n_h = window.n_uavs, window.horizon_steps
    pairs = [(a, b) for a in range(n_u) for b in range(a + 1, n_u)]
    m.c07_separation = pyo.ConstraintList()
    for a, b in pairs:
        for k in range(1, n_h + 1):
            m.c07_separation.add((m.x[a, k] - m.x[b, k]) ** 2 + (m.y[a, k] - m.y[b, k]) ** 2
                                 >= window.separation_min_m ** 2)


def _buildings_8_9(m: pyo.ConcreteModel, window: Window, boxes: np.ndarray) -> None:
    """Buildings (8)–(9) at the samples: the face set ``F``, the binaries ``mu`` (30), the big-M
    face sides ``c08_face`` and "outside some face of every building" ``c09_outside``."""
    faces = building_faces(window.buildings)
    n_f = faces.n_faces
    m.F = pyo.RangeSet(0, n_f - 1) if n_f else pyo.Set(initialize=[])
    per_building = {h: [int(f) for f in np.flatnonzero(faces.building == h)]
                    for h in range(len(window.buildings))}
    m.mu = pyo.Var(m.U, m.T1, m.F, domain=pyo.Binary)  # (30)
    m.c08_face = pyo.ConstraintList()
    m.c09_outside = pyo.ConstraintList()
    for a in m.U:
        z = window.uavs[a].altitude_m
        for k in m.T1:
            for f in range(n_f):
                nu, d = faces.normal[f], float(faces.offset[f])
                lo_f, _ = _affine_range(nu, d, boxes[a, k], z)
                big_m = max(0.0, -lo_f)
                side = m.x[a, k] * nu[0] + m.y[a, k] * nu[1] + nu[2] * z + d
                m.c08_face.add(side >= -m.mu[a, k, f] * big_m)
            for fs in per_building.values():
                m.c09_outside.add(sum(m.mu[a, k, f] for f in fs) <= len(fs) - 1)


def _line_of_sight_15_25(m: pyo.ConcreteModel, window: Window, opt: FormulationOptions,
                         boxes: np.ndarray) -> None:
    """Line of sight (15)–(25) from every UAV to every target's predicted position at every
    sample: the binaries ``psi``, ``phi_bar``, ``beta``, ``omega``, ``psi_bar`` (30), the building
    set ``Hb`` and the groups ``c15``, ``c16``, ``c17_19``, ``c21_22``, ``c24_25`` and (for
    ``los="segment"``) ``segment_side``."""
    los_faces = building_faces(window.buildings, window.los_margin_m)
    tgt = window.predicted_xyz  # (J, H+1, 3)
    m.psi = pyo.Var(m.U, m.T1, m.J, domain=pyo.Binary)  # (30): line of sight counts
    m.phi_bar = pyo.Var(m.U, m.T1, m.J, m.F, pyo.RangeSet(0, los_faces.edge_mask.shape[1] - 1),
                        domain=pyo.Binary)
    m.beta = pyo.Var(m.U, m.T1, m.J, m.F, domain=pyo.Binary)
    m.omega = pyo.Var(m.U, m.T1, m.J, m.F, domain=pyo.Binary)
    n_b = len(window.buildings)
    m.Hb = pyo.RangeSet(0, n_b - 1) if n_b else pyo.Set(initialize=[])
    m.psi_bar = pyo.Var(m.U, m.T1, m.J, m.Hb, domain=pyo.Binary)
    m.c15 = pyo.ConstraintList()
    m.c16 = pyo.ConstraintList()
    m.c17_19 = pyo.ConstraintList()
    m.c21_22 = pyo.ConstraintList()
    m.c24_25 = pyo.ConstraintList()
    m.segment_side = pyo.ConstraintList()
    de, me = plucker(los_faces.edge_a, los_faces.edge_b)
    los_per_building = {h: [int(f) for f in np.flatnonzero(los_faces.building == h)] for h in range(n_b)}
    for a in m.U:
        z = window.uavs[a].altitude_m
        for k in m.T1:
            box = boxes[a, k]
            for j in m.J:
                t = tgt[j, k]
                for h, fs in los_per_building.items():
                    for f in fs:
                        _face_entry_15_19(m, opt, los_faces, (de[f], me[f]), (a, k, j, f), t, box, z)
                    _building_clear_20_24(m, (a, k, j, h), fs)
                if n_b:  # (23), (25)
                    m.c24_25.add(1 - m.psi[a, k, j] <= n_b - sum(m.psi_bar[a, k, j, h] for h in range(n_b)))


def _face_entry_15_19(m: pyo.ConcreteModel, opt: FormulationOptions, los_faces: Faces,
                      edges: tuple[np.ndarray, np.ndarray], index: tuple[int, int, int, int],
                      t: np.ndarray, box: np.ndarray, z: float) -> None:
    """Whether the sight line of ``index = (a, k, j, f)`` (UAV, sample, target, face) enters face
    ``f``: (15)–(16) per edge, the segment side ``omega`` and (17)–(19) for ``beta`` (1: not
    entered). ``edges`` are the Plücker coordinates ``(d, m)`` ``(E, 3)`` of the face's edges,
    ``t`` the target's predicted position, ``box`` the UAV's reachable box, ``z`` its altitude."""
    a, k, j, f = index
    n_e = int(los_faces.edge_mask[f].sum())
    s_t = float(los_faces.normal[f] @ t + los_faces.offset[f])
    if opt.los == "segment" and s_t >= 0:
        m.beta[a, k, j, f].fix(1)  # the entry would lie beyond the target
        m.omega[a, k, j, f].fix(0)
        for e in range(los_faces.edge_mask.shape[1]):
            m.phi_bar[a, k, j, f, e].fix(0)
        return
    de, me = edges
    for e in range(los_faces.edge_mask.shape[1]):
        if e >= n_e:
            m.phi_bar[a, k, j, f, e].fix(0)
            continue
        _edge_side_15_16(m, (a, k, j, f, e), de[e], me[e], t, box, z)
    phi_sum = sum(m.phi_bar[a, k, j, f, e] for e in range(n_e))  # (17)
    if opt.los == "segment":
        nu, d = los_faces.normal[f], float(los_faces.offset[f])
        s_lo, s_hi = _affine_range(nu, d, box, z)
        s = m.x[a, k] * nu[0] + m.y[a, k] * nu[1] + nu[2] * z + d
        m.segment_side.add(s >= -(1 - m.omega[a, k, j, f]) * max(0.0, -s_lo))
        m.segment_side.add(
            s <= -EPS_SIDE + m.omega[a, k, j, f] * (max(0.0, s_hi) + EPS_SIDE))
        need = n_e + 1
        agree = phi_sum + m.omega[a, k, j, f]
    else:
        m.omega[a, k, j, f].fix(0)
        need, agree = n_e, phi_sum
    m.c17_19.add(m.beta[a, k, j, f] <= need - agree)  # (18)
    m.c17_19.add(m.beta[a, k, j, f] * need >= need - agree)  # (19)


def _edge_side_15_16(m: pyo.ConcreteModel, index: tuple[int, int, int, int, int], de: np.ndarray,
                     me: np.ndarray, t: np.ndarray, box: np.ndarray, z: float) -> None:
    """(15)–(16) for edge ``e`` of ``index = (a, k, j, f, e)`` with Plücker coordinates
    ``(de, me)``: ``phi_bar = 1 ⇒ g ≥ 0``, ``phi_bar = 0 ⇒ g ≤ −ε`` (closed faces)."""
    a, k, j, f, e = index
    # G(p) = (t × (b − a) − a × b)·p + t·(a × b);  g = −G enters-positive
    coef = -(np.cross(t, de) - me)
    const = -float(t @ me)
    g_lo, g_hi = _affine_range(coef, const, box, z)
    size = float(np.linalg.norm(coef[:2]) + abs(coef[2] * z) + abs(const))
    eps = EPS_SIDE * size / (1.0 + float(np.linalg.norm(t)))
    g = coef[0] * m.x[a, k] + coef[1] * m.y[a, k] + coef[2] * z + const
    m.c15.add(g >= -(1 - m.phi_bar[a, k, j, f, e]) * max(0.0, -g_lo))
    m.c16.add(g <= -eps + m.phi_bar[a, k, j, f, e] * (max(0.0, g_hi) + eps))


def _building_clear_20_24(m: pyo.ConcreteModel, index: tuple[int, int, int, int], fs: list[int]) -> None:
    """(20)–(22): ``psi_bar`` of ``index = (a, k, j, h)`` is 1 iff no face ``fs`` of building ``h``
    is entered, and (24): the line of sight needs every building clear."""
    a, k, j, h = index
    for f in fs:
        m.c21_22.add(m.psi_bar[a, k, j, h] <= m.beta[a, k, j, f])
    m.c21_22.add(1 - m.psi_bar[a, k, j, h] <= len(fs) - sum(m.beta[a, k, j, f] for f in fs))
    m.c24_25.add(m.psi[a, k, j] <= m.psi_bar[a, k, j, h])  # (24)


def _comms(m: pyo.ConcreteModel, window: Window, boxes: np.ndarray) -> None:
    """Comms (:math:`N_i(t)` of (10)): ``link`` is 1 only while a neighbour is within the planning
    UAV's radius (big-M from the reachable boxes; fixed to 1 for the planning UAV itself and
    without ``window.comm_limited``): ``comms``."""
    m.link = pyo.Var(m.U, m.T1, domain=pyo.Binary)
    m.comms = pyo.ConstraintList()
    c0 = window.uavs[0].comm_radius_m
    for a in m.U:
        for k in m.T1:
            if a == 0 or not window.comm_limited:
                m.link[a, k].fix(1)
                continue
            span = (boxes[a, k, :, 1] - boxes[0, k, :, 0], boxes[0, k, :, 1] - boxes[a, k, :, 0])
            big = float(np.sum(np.maximum(np.abs(span[0]), np.abs(span[1])) ** 2))
            dz2 = (window.uavs[a].altitude_m - window.uavs[0].altitude_m) ** 2  # ||P_a - P_i||, P = (x, y, Z)
            lhs = (m.x[a, k] - m.x[0, k]) ** 2 + (m.y[a, k] - m.y[0, k]) ** 2
            if dz2 > 0:  # (only then: same-altitude models stay as they were written before)
                lhs = lhs + dz2
            m.comms.add(lhs <= c0 ** 2 + (1 - m.link[a, k]) * (big + dz2))


def _selection_10(m: pyo.ConcreteModel, window: Window, boxes: np.ndarray) -> None:
    """The measurement selection of the fusion (10): ``counts`` = ψ ∧ link (and within radar
    range if set): ``c10_select``."""
    tgt = window.predicted_xyz  # (J, H+1, 3)
    m.counts = pyo.Var(m.U, m.T1, m.J, domain=pyo.Binary)  # ψ ∧ link: the measurement is fused
    m.c10_select = pyo.ConstraintList()
    for a in m.U:
        radar = window.uavs[a].radar
        for k in m.T1:
            for j in m.J:
                m.c10_select.add(m.counts[a, k, j] <= m.psi[a, k, j])
                m.c10_select.add(m.counts[a, k, j] <= m.link[a, k])
                if radar.range_max_m is not None:
                    t = tgt[j, k]
                    dz2 = (window.uavs[a].altitude_m - t[2]) ** 2
                    dist2 = (m.x[a, k] - t[0]) ** 2 + (m.y[a, k] - t[1]) ** 2 + dz2
                    far2 = float(np.sum(np.max(np.abs(boxes[a, k] - t[:2, None]), axis=1) ** 2)) + dz2
                    big = max(0.0, far2 - radar.range_max_m ** 2)  # from the reachable box
                    m.c10_select.add(dist2 <= radar.range_max_m ** 2 + (1 - m.counts[a, k, j]) * big)


def _objective_1(m: pyo.ConcreteModel, window: Window) -> None:
    r"""Objective (1), right-endpoint rule: ``obj`` :math:`= \sum_k\sum_j \Delta t\,\gamma_{jk}
    |\Sigma^+_{jk}|_{xy}`."""
    gam = window.gamma  # (J, H)
    dt = window.dt_s
    m.obj = pyo.Objective(expr=sum(
        dt * float(gam[j, k - 1]) * (m.Sp[j, k, 0, 0] * m.Sp[j, k, 1, 1] - m.Sp[j, k, 0, 1] ** 2)
        for j in m.J for k in m.T1), sense=pyo.minimize)


def tighten(m: pyo.ConcreteModel, window: Window) -> None:
    r"""Valid tightenings that keep the optimum (and every plan's objective):

    - ``reach``: :math:`\|P_k - P_0\| \le k\,S_{\max}\Delta t` (a convex cut; the boxes are looser);
    - hidden measurements fixed to 0 where :func:`minlp_track.exact.shadows.sight_possible` proves that
      no reachable point sees the target (or talks to the planning UAV);
    - ``D``: the objective's determinants as variables, bounded below by those of the
      information bound's covariances :math:`\Sigma^{lb} \preceq \Sigma^+` (Loewner, so their
      diagonals also bound :math:`\Sigma^+`'s), with a linear objective
      :math:`\sum \Delta t\,\gamma_{jk} D_{jk}`: SCIP's dual bound then starts at the
      information bound instead of a negative McCormick value.
    """
    from ..information_bound import lower_covariances
    from ..shadows import reachable_discs

    cov_lb, possible = lower_covariances(window)
    centres, radii = reachable_discs(window)
    m.reach = pyo.ConstraintList()
    for a in m.U:
        for k in m.T1:
            m.reach.add((m.x[a, k] - centres[a, 0]) ** 2 + (m.y[a, k] - centres[a, 1]) ** 2
                        <= radii[a, k - 1] ** 2)
            for j in m.J:
                if not possible[a, k - 1, j]:
                    m.counts[a, k, j].fix(0)
    det_lb = cov_lb[..., 0, 0] * cov_lb[..., 1, 1] - cov_lb[..., 0, 1] ** 2  # (H, J)
    m.D = pyo.Var(m.J, m.T1, bounds=lambda _, j, k: (max(0.0, float(det_lb[k - 1, j])), None))
    m.D_def = pyo.Constraint(m.J, m.T1, rule=lambda mdl, j, k: mdl.D[j, k] == (
        mdl.Sp[j, k, 0, 0] * mdl.Sp[j, k, 1, 1] - mdl.Sp[j, k, 0, 1] ** 2))
    for j in m.J:
        for k in m.T1:
            for r in range(4):
                var = m.Sp[j, k, r, r]
                lo = float(cov_lb[k - 1, j, r, r])
                if var.ub is not None:
                    lo = min(lo, var.ub)
                if var.lb is None or var.lb < lo:
                    var.setlb(lo)
    gam = window.gamma
    m.obj.deactivate()
    m.obj_tight = pyo.Objective(expr=sum(window.dt_s * float(gam[j, k - 1]) * m.D[j, k]
                                         for j in m.J for k in m.T1), sense=pyo.minimize)


def _covariance_block(m: pyo.ConcreteModel, window: Window) -> None:
    """Σ⁻, Y⁻, Σ⁺ per target and sample with (10)–(14) in the evaluator's discrete rule:
    the covariance variables and their symmetry (13), the prediction and prior inverse (13),
    the lifted measurement information :math:`W = R^{-1}` and the fused update (10)–(14)."""
    _covariance_variables_13(m, window)
    _prediction_13(m, window)
    _measurement_lift(m, window)
    _update_10_14(m, window)


#: The 10 entries (r <= c) of a symmetric 4 × 4 matrix.
_UPPER = tuple((r, c) for r in range(4) for c in range(r, 4))


def _kalman_bucy_block(m: pyo.ConcreteModel, window: Window, opt: FormulationOptions) -> None:
    r"""Σ per target over each step as the solution of the Kalman–Bucy equations (12)–(14),
    collocated (the continuous rule of :mod:`minlp_track.problem.objective` with one sub-interval):

    .. math:: \frac{d\Sigma_{jk}}{d\tau} = \Delta t\,\big(F\Sigma_{jk} + \Sigma_{jk}F^\top + \bar Q
              - \Sigma_{jk}H^\top \bar S_{jk} H\Sigma_{jk}\big),\quad \tau \in [0, 1],\qquad
              \bar S_{jk} = S_{jk}/\Delta t,

    with :math:`S_{jk}` the fused information (10) of the step's end (:func:`_fused_information`,
    the lifted :math:`W = R^{-1}` of :func:`_measurement_lift`) held over the step, written with
    (14) substituted (:math:`K R K^\top = \Sigma H^\top \bar R^{-1} H \Sigma`). ``Sig[j, k, r, c,
    τ]`` (r ≤ c: the matrix is symmetric) on the ``pyomo.dae`` ContinuousSet ``tau``, its
    derivative ``dSig``, the ODE ``c12_14_riccati``, the continuity ``c13_start`` (step k starts
    where step k − 1 ended; step 1 at the track's covariance) and ``c13_end`` tying ``Sp`` (Σ at
    the step's end, which the objective (1) reads) to it. Discretised by
    ``TransformationFactory("dae.collocation")`` with ``LAGRANGE-RADAU``,
    ``opt.collocation_elements`` finite elements of ``opt.collocation_points`` points (the
    scheme's order at the elements' ends is 2 ncp − 1)."""
    from pyomo.dae import ContinuousSet, DerivativeVar

    _measurement_lift(m, window)
    prior_max, post_max = _no_information_covariances(window)
    # |Σ(τ)_rc| within step k: below the no-information flow from the step's start (Loewner:
    # information only shrinks it), whose diagonals are convex in time (position variance: a cubic
    # with a non-negative second derivative; velocity variance: increasing), so below the larger
    # of their values at the step's two ends; 10 % room for the collocation error
    begin = np.concatenate([np.asarray(window.track_cov, dtype=float)[None], post_max[:-1]])  # (H, J, 4, 4)
    lim = 1.1 * np.maximum(np.diagonal(begin, axis1=2, axis2=3), np.diagonal(prior_max, axis1=2, axis2=3))
    start = np.asarray(window.track_cov, dtype=float)
    dt, q = float(window.dt_s), float(window.process_noise_psd)
    m.A = pyo.RangeSet(0, 3)
    m.E = pyo.Set(initialize=_UPPER, dimen=2)
    m.tau = ContinuousSet(bounds=(0.0, 1.0))
    m.Sig = pyo.Var(m.J, m.T1, m.E, m.tau, bounds=lambda _, j, k, r, c, t: (
        (0.0, float(lim[k - 1, j, r])) if r == c else
        (-math.sqrt(lim[k - 1, j, r] * lim[k - 1, j, c]), math.sqrt(lim[k - 1, j, r] * lim[k - 1, j, c]))))
    m.dSig = DerivativeVar(m.Sig, wrt=m.tau)
    m.Sp = pyo.Var(m.J, m.T1, m.E, bounds=_symmetric_bounds(post_max))  # upper triangle: see sym()
    info = {(j, k): _fused_information(m, window, j, k) for j in m.J for k in m.T1}

    def sig(mdl: Any, j: int, k: int, r: int, c: int, t: float) -> Any:
        return mdl.Sig[j, k, min(r, c), max(r, c), t]

    def riccati(mdl: Any, j: int, k: int, r: int, c: int, t: float) -> Any:
        if t == 0.0:
            return pyo.Constraint.Skip
        # F Σ + Σ Fᵀ: F = [[0, I], [0, 0]] moves rows / columns 2, 3 up to 0, 1
        drift = ((sig(mdl, j, k, r + 2, c, t) if r < 2 else 0.0)
                 + (sig(mdl, j, k, r, c + 2, t) if c < 2 else 0.0))
        noise = q if (r == c and r >= 2) else 0.0
        s = info[j, k]
        gain = sum(sig(mdl, j, k, r, a, t) * s[a][b] * sig(mdl, j, k, b, c, t)
                   for a in range(2) for b in range(2))
        return mdl.dSig[j, k, r, c, t] == dt * (drift + noise) - gain

    m.c12_14_riccati = pyo.Constraint(m.J, m.T1, m.E, m.tau, rule=riccati)

    def first(mdl: Any, j: int, k: int, r: int, c: int) -> Any:
        before = float(start[j, r, c]) if k == 1 else mdl.Sig[j, k - 1, r, c, 1.0]
        return mdl.Sig[j, k, r, c, 0.0] == before

    m.c13_start = pyo.Constraint(m.J, m.T1, m.E, rule=first)
    m.c13_end = pyo.Constraint(m.J, m.T1, m.E, rule=lambda mdl, j, k, r, c: (
        mdl.Sp[j, k, r, c] == mdl.Sig[j, k, r, c, 1.0]))
    pyo.TransformationFactory("dae.collocation").apply_to(
        m, wrt=m.tau, nfe=opt.collocation_elements, ncp=opt.collocation_points, scheme="LAGRANGE-RADAU")


def _explicit_covariance_block(m: pyo.ConcreteModel, window: Window) -> None:
    r"""Σ⁺ per target and sample as variables ``Sp`` (bounded and symmetric as in the inverse form)
    with the measurement information lifted as there (:func:`_measurement_lift`), and the update
    written out (``c10_14_explicit``): no Σ⁻ or Y variables, one division per target and step.

    With :math:`P = H\Sigma^-H^\top` (the position block of the prior) and :math:`F` the fused
    information (10), the information-form update :math:`\Sigma^+ = (Y^- + H^\top F H)^{-1}`
    equals (push-through identity, valid for every :math:`F \succeq 0`, :math:`F = 0` included)

    .. math:: \Sigma^+ = \Sigma^- - \Sigma^- H^\top K H \Sigma^-, \qquad
              K = (I + F P)^{-1} F,

    a 2 × 2 inverse whose determinant :math:`\det(I + FP) = 1 + \operatorname{tr}(FP) +
    \det F \det P \ge 1` never vanishes; it is the variable ``K_den`` (bounded below by 1, above
    through the bounds of :math:`F` and :math:`P`), so a relaxation never divides by a range
    containing zero; its upper bound is the smaller of the trace bound and
    :math:`\det P^{\max} / \det P^{lb}` (the information bound's covariances). ``Sm_expr``
    (Σ⁻, linear in the previous Σ⁺) and ``K_expr`` are named expressions, so a solver that reads
    the model as a DAG (MAiNGO) shares them."""
    phi, qd = window.transition
    _, post_max = _no_information_covariances(window)
    idx = pyo.RangeSet(0, 3)
    m.A = idx
    m.E = pyo.Set(initialize=_UPPER, dimen=2)
    m.Sp = pyo.Var(m.J, m.T1, m.E, bounds=_symmetric_bounds(post_max))  # upper triangle: see sym()

    def prior(mdl: Any, j: int, k: int, r: int, c: int) -> Any:
        if k == 1:
            base = np.asarray(window.track_cov[j])
            return float((phi @ base @ phi.T + qd)[r, c])
        return sum(float(phi[r, a] * phi[c, b]) * sym(mdl.Sp, j, k - 1, a, b)
                   for a in range(4) for b in range(4) if phi[r, a] * phi[c, b] != 0.0) + float(qd[r, c])

    m.Sm_expr = pyo.Expression(m.J, m.T1, idx, idx, rule=prior)
    _measurement_explicit(m, window)
    two = pyo.RangeSet(0, 1)
    prior_max, _ = _no_information_covariances(window)

    def shift(mdl: Any, j: int, k: int) -> list[list[Any]]:  # I + F P
        f = _fused_information(mdl, window, j, k)
        p = [[mdl.Sm_expr[j, k, a, b] for b in range(2)] for a in range(2)]
        return [[(1.0 if a == b else 0.0) + f[a][0] * p[0][b] + f[a][1] * p[1][b] for b in range(2)]
                for a in range(2)]

    from ..information_bound import lower_covariances

    cov_lb, _ = lower_covariances(window)  # Σ^lb ⪯ Σ⁺ (Loewner), per step and target

    def det_bounds(_: Any, j: int, k: int) -> tuple[float, float]:
        # det(I + FP) = 1 + tr(FP) + det F det P, with det F <= f00 f11 and det P <= p00 p11; and
        # det(I + FP) = det P / det P⁺ (P⁺ = P (I + FP)⁻¹ the posterior position block), with
        # det P <= det of the no-information prior's block and det P⁺ >= that of Σ^lb's
        fmax = [sum(max(abs(b) for b in m.W[a, k, j, i].bounds) for a in m.U) for i in range(3)]
        pmax = prior_max[k - 1, j]
        trace = fmax[0] * pmax[0, 0] + 2 * fmax[1] * abs(pmax[0, 1]) + fmax[2] * pmax[1, 1]
        ub = 1.0 + trace + fmax[0] * fmax[2] * pmax[0, 0] * pmax[1, 1]
        low = cov_lb[k - 1, j, :2, :2]
        det_low = float(low[0, 0] * low[1, 1] - low[0, 1] ** 2)
        if det_low > 0:
            ub = min(ub, float(np.linalg.det(pmax[:2, :2])) / det_low)
        return 1.0, float(max(ub, 1.0))

    # the denominator as a variable bounded below by 1: a relaxation cannot let it reach zero
    m.K_den = pyo.Var(m.J, m.T1, bounds=det_bounds)
    m.K_den_expr = pyo.Expression(m.J, m.T1, rule=lambda mdl, j, k: (
        lambda mm: mm[0][0] * mm[1][1] - mm[0][1] * mm[1][0])(shift(mdl, j, k)))
    m.c10_14_denominator = pyo.Constraint(m.J, m.T1, rule=lambda mdl, j, k:
                                          mdl.K_den[j, k] == mdl.K_den_expr[j, k])

    def gain(mdl: Any, j: int, k: int, r: int, c: int) -> Any:
        f = _fused_information(mdl, window, j, k)
        mm = shift(mdl, j, k)
        adj = [[mm[1][1], -mm[0][1]], [-mm[1][0], mm[0][0]]]
        return (adj[r][0] * f[0][c] + adj[r][1] * f[1][c]) / mdl.K_den[j, k]

    m.K_expr = pyo.Expression(m.J, m.T1, two, two, rule=gain)
    m.c10_14_explicit = pyo.Constraint(m.J, m.T1, m.E, rule=lambda mdl, j, k, r, c: (
        mdl.Sp[j, k, r, c] == mdl.Sm_expr[j, k, r, c] - sum(
            mdl.Sm_expr[j, k, r, a] * mdl.K_expr[j, k, a, b] * mdl.Sm_expr[j, k, b, c]
            for a in range(2) for b in range(2))))


def _no_information_covariances(window: Window) -> tuple[np.ndarray, np.ndarray]:
    """``(prior_max, post_max)`` ``(H, J, 4, 4)``: Σ⁻ and Σ⁺ if nothing were measured — upper
    bounds (Loewner) on every plan's Σ⁻ and Σ⁺."""
    phi, qd = window.transition
    n_h = window.horizon_steps
    zero = np.zeros((1, n_h, window.n_targets, 2, 2))
    post_max = propagate(window, zero)[0]  # (H, J, 4, 4): no-information posteriors (= priors)
    prior_max = np.empty_like(post_max)
    prev = np.asarray(window.track_cov)
    for k in range(n_h):
        prior_max[k] = phi @ prev @ phi.T + qd
        prev = post_max[k]
    return prior_max, post_max


def _symmetric_bounds(mat: np.ndarray) -> Any:
    """A bounds rule ``(model, j, k, r, c)`` for a symmetric matrix variable below ``mat``
    (``(H, J, 4, 4)`` or one ``(4, 4)``): diagonals in ``[0, v_rr]``, off-diagonals by
    Cauchy–Schwarz."""
    def rule(_: Any, j: int, k: int, r: int, c: int) -> tuple[float, float]:
        v = mat[k - 1, j] if mat.ndim == 4 else mat
        lim = math.sqrt(max(v[r, r], 0.0) * max(v[c, c], 0.0))
        return ((0.0, lim) if r == c else (-lim, lim))
    return rule


def _covariance_variables_13(m: pyo.ConcreteModel, window: Window) -> None:
    """The matrix variables of (13): ``Sm`` (Σ⁻), ``Sp`` (Σ⁺) and ``Ym`` (Y⁻ = (Σ⁻)⁻¹), each
    symmetric and so written once — over the upper triangle ``E`` (r ≤ c; read an entry through
    :func:`sym`) — bounded by the no-information covariances and :math:`Q_d^{-1}`."""
    _, qd = window.transition
    prior_max, post_max = _no_information_covariances(window)
    yq = np.linalg.inv(qd)
    m.A = pyo.RangeSet(0, 3)
    m.E = pyo.Set(initialize=_UPPER, dimen=2)
    m.Sm = pyo.Var(m.J, m.T1, m.E, bounds=_symmetric_bounds(prior_max))  # Σ⁻
    m.Sp = pyo.Var(m.J, m.T1, m.E, bounds=_symmetric_bounds(post_max))  # Σ⁺ ⪯ no-information
    m.Ym = pyo.Var(m.J, m.T1, m.E, bounds=lambda _, j, k, r, c: (
        (0.0, yq[r, r]) if r == c else (-math.sqrt(yq[r, r] * yq[c, c]), math.sqrt(yq[r, r] * yq[c, c]))))


def sym(var: Any, j: int, k: int, r: int, c: int) -> Any:
    """Entry ``(r, c)`` of the symmetric matrix variable ``var`` of target ``j`` at sample ``k``
    (stored over the upper triangle only)."""
    return var[j, k, min(r, c), max(r, c)]


def _prediction_13(m: pyo.ConcreteModel, window: Window) -> None:
    r"""(13) between measurements, exactly: the prediction ``c13_predict``
    :math:`\Sigma^-_k = \Phi\Sigma^+_{k-1}\Phi^\top + Q_d` and the prior inverse
    ``c13_prior_inverse`` :math:`\Sigma^- Y^- = I` (bilinear), each over the upper triangle only
    (both sides are symmetric). The ten upper entries of :math:`\Sigma^- Y^- = I` determine the
    symmetric :math:`Y^-` uniquely: as a linear map of :math:`Y^-` their determinant is the product
    of the leading principal minors of :math:`\Sigma^-`, positive for every positive definite
    :math:`\Sigma^-` (a test checks it), so the rows are independent and as many as the unknowns."""
    phi, qd = window.transition

    def prior(mdl: Any, j: int, k: int, r: int, c: int) -> Any:
        # Σ⁻_k = Φ Σ⁺_{k−1} Φᵀ + Q_d  (the exact solution of (13) without measurements)
        if k == 1:
            base = np.asarray(window.track_cov[j])
            return mdl.Sm[j, k, r, c] == float((phi @ base @ phi.T + qd)[r, c])
        return mdl.Sm[j, k, r, c] == sum(phi[r, a] * sym(mdl.Sp, j, k - 1, a, b) * phi[c, b]
                                         for a in range(4) for b in range(4)
                                         if phi[r, a] * phi[c, b] != 0.0) + float(qd[r, c])

    m.c13_predict = pyo.Constraint(m.J, m.T1, m.E, rule=prior)
    m.c13_prior_inverse = pyo.Constraint(m.J, m.T1, m.E, rule=lambda mdl, j, k, r, c: sum(
        sym(mdl.Sm, j, k, r, a) * sym(mdl.Ym, j, k, a, c) for a in range(4)) == (1.0 if r == c else 0.0))


def _eccentricity(q: float, lp4: float, dz: float) -> float:
    r"""The lifted :math:`E\cos^2\varphi` of the measurement covariance at ``q`` = ρ² (m²)."""
    return 0.5 * (1.0 + lp4 * (q - dz * dz) / (q + dz * dz))


def _lift_bounds(window: Window, keys: list[tuple[int, int, int]]
                 ) -> dict[str, dict[tuple[int, int, int], tuple[float, float]]]:
    r"""Bounds over each UAV's reachable box, per ``(a, k, j)`` of ``keys``, of the lifted
    variables of the measurement information: ``"q"`` (ρ², m²), ``"e"`` (:math:`E\cos^2\varphi`)
    and ``"w"`` (the diagonal of :math:`W = R^{-1}`, 1/m²)."""
    boxes = _reachable_boxes(window)
    bounds: dict[str, dict[tuple[int, int, int], tuple[float, float]]] = {n: {} for n in ("q", "e", "w")}
    for a, k, j in keys:
        u = window.uavs[a]
        t = window.predicted_xyz[j, k]
        dz = float(t[2] - u.altitude_m)
        gap = np.maximum(np.maximum(boxes[a, k, :, 0] - t[:2], t[:2] - boxes[a, k, :, 1]), 0.0)
        far = np.max(np.abs(boxes[a, k] - t[:2, None]), axis=1)
        q_lo, q_hi = float(gap @ gap) + RHO2_FLOOR_M2, float(far @ far) + RHO2_FLOOR_M2
        lp4 = math.exp(-(u.radar.elevation_std_rad**2) / 2) ** 4
        lt = math.exp(-(u.radar.azimuth_std_rad**2) / 2)
        lp = lp4**0.25
        bounds["q"][a, k, j] = (q_lo, q_hi)
        bounds["e"][a, k, j] = (_eccentricity(q_lo, lp4, dz), _eccentricity(q_hi, lp4, dz))
        # λ_min(R) ≥ min(σ_r² L² cos²φ, ρ² λ_φ² (1 − λ_θ⁴)/2): first-order (Hoeffding) terms of the
        # range and azimuth noise, both increasing in ρ; so ‖W‖ ≤ 1/that at the nearest point
        lam = min(u.radar.range_std_m**2 * (lt * lp) ** 2 * q_lo / (q_lo + dz * dz),
                  q_lo * lp**2 * 0.5 * (1.0 - lt**4))
        bounds["w"][a, k, j] = (0.0, 1.0 / lam)
    return bounds


def _measurement_lift(m: pyo.ConcreteModel, window: Window) -> None:
    """The measurement information per ``(u, k, j)``: :math:`W = R^{-1}` of the measurement
    covariance, lifted — ρ² ``q``, ``c2t`` = cos 2θ, ``s2t`` = sin 2θ, ``ecc`` = E cos²φ and ``W``
    are bounded variables defined by the bilinear equations ``lift``, so the model never divides
    (dividing over a box that nears the nadir misled SCIP into a false "infeasible")."""
    keys, _ = _measurement_variables(m, window)
    for a, k, j, dx, dy, dz, lp4 in _measurement_geometry(m, window, keys):
        q = m.q[a, k, j]
        m.lift.add(q == dx * dx + dy * dy + RHO2_FLOOR_M2)
        m.lift.add(m.c2t[a, k, j] * q == dx * dx - dy * dy)
        m.lift.add(m.s2t[a, k, j] * q == 2.0 * dx * dy)
        m.lift.add(m.ecc[a, k, j] * (q + dz * dz) == 0.5 * ((q + dz * dz) + lp4 * (q - dz * dz)))
        rxx, rxy, ryy = ground_covariance_from_parts(dx, dy, dz, q, m.c2t[a, k, j], m.s2t[a, k, j],
                                                     m.ecc[a, k, j], window.uavs[a].radar)
        w11, w12, w22 = (m.W[a, k, j, i] for i in range(3))
        m.lift.add(rxx * w11 + rxy * w12 == 1.0)  # R W = I
        m.lift.add(rxx * w12 + rxy * w22 == 0.0)
        m.lift.add(rxy * w12 + ryy * w22 == 1.0)


def _measurement_variables(m: pyo.ConcreteModel, window: Window
                           ) -> tuple[list[tuple[int, int, int]], dict[str, Any]]:
    """The measurement variables ``q``, ``c2t``, ``s2t``, ``ecc``, ``W`` per ``(u, k, j)`` with
    their bounds (:func:`_lift_bounds`) and the empty row list ``lift``: ``(keys, bounds)``."""
    n_h = window.horizon_steps
    m.lift = pyo.ConstraintList()
    keys = [(a, k, j) for a in range(window.n_uavs) for k in range(1, n_h + 1)
            for j in range(window.n_targets)]
    bounds = _lift_bounds(window, keys)
    m.q = pyo.Var(keys, bounds=lambda _, a, k, j: bounds["q"][a, k, j])
    m.c2t = pyo.Var(keys, bounds=(-1.0, 1.0))
    m.s2t = pyo.Var(keys, bounds=(-1.0, 1.0))
    m.ecc = pyo.Var(keys, bounds=lambda _, a, k, j: bounds["e"][a, k, j])
    m.W = pyo.Var(keys, pyo.RangeSet(0, 2), bounds=lambda _, a, k, j, i: (
        bounds["w"][a, k, j] if i != 1 else (-bounds["w"][a, k, j][1], bounds["w"][a, k, j][1])))
    return keys, bounds


def _measurement_geometry(m: pyo.ConcreteModel, window: Window, keys: list[tuple[int, int, int]]
                          ) -> Iterator[tuple[int, int, int, Any, Any, float, float]]:
    """Per ``(a, k, j)`` of ``keys``: the target-minus-UAV offsets (``dx``, ``dy`` expressions of
    the position variables, ``dz`` a number) and :math:`\\lambda_\varphi^4` of the UAV's radar."""
    for a, k, j in keys:
        u = window.uavs[a]
        t = window.predicted_xyz[j, k]
        lp4 = math.exp(-(u.radar.elevation_std_rad**2) / 2) ** 4
        yield a, k, j, t[0] - m.x[a, k], t[1] - m.y[a, k], float(t[2] - u.altitude_m), lp4


def _measurement_explicit(m: pyo.ConcreteModel, window: Window) -> None:
    r"""The measurement information of the explicit form: the same variables as
    :func:`_measurement_lift`, each defined explicitly (``lift``) — :math:`q = \rho^2`,
    :math:`\cos 2\theta = (\Delta x^2 - \Delta y^2)/q`, :math:`\sin 2\theta = 2\Delta x\Delta y/q`,
    :math:`E\cos^2\varphi`, and :math:`W = R^{-1} = \operatorname{adj}R / \det R` — with
    :math:`\det R` the variable ``R_det``. Every denominator is a variable (or a positive sum of
    one) whose box is bounded away from zero: :math:`q \ge` the nearest reachable ground range²
    plus the floor, :math:`\det R \ge \lambda^2` with :math:`\lambda \le \lambda_{\min}(R)` over
    the box (the bound of ``W`` in :func:`_lift_bounds`), and above
    :math:`\det R \le (\operatorname{tr} R / 2)^2` with the trace bounded over the box."""
    keys, bounds = _measurement_variables(m, window)

    def det_bounds(_: Any, a: int, k: int, j: int) -> tuple[float, float]:
        u = window.uavs[a]
        kk, _l4, _lp4, sr2 = radar_constants(u.radar)
        dz = float(window.predicted_xyz[j, k, 2] - u.altitude_m)
        q_hi = bounds["q"][a, k, j][1]
        trace = max(kk, 0.0) * q_hi + (q_hi + dz * dz + sr2) * max(1.0, bounds["e"][a, k, j][1])
        lam = 1.0 / bounds["w"][a, k, j][1]
        return lam * lam, max(lam * lam, 0.25 * trace * trace)

    m.R_det = pyo.Var(keys, bounds=det_bounds)
    for a, k, j, dx, dy, dz, lp4 in _measurement_geometry(m, window, keys):
        q = m.q[a, k, j]
        m.lift.add(q == dx * dx + dy * dy + RHO2_FLOOR_M2)
        m.lift.add(m.c2t[a, k, j] == (dx * dx - dy * dy) / q)
        m.lift.add(m.s2t[a, k, j] == 2.0 * dx * dy / q)
        m.lift.add(m.ecc[a, k, j] == 0.5 * (1.0 + lp4 * (q - dz * dz) / (q + dz * dz)))
        rxx, rxy, ryy = ground_covariance_from_parts(dx, dy, dz, q, m.c2t[a, k, j], m.s2t[a, k, j],
                                                     m.ecc[a, k, j], window.uavs[a].radar)
        m.lift.add(m.R_det[a, k, j] == rxx * ryy - rxy * rxy)
        m.lift.add(m.W[a, k, j, 0] == ryy / m.R_det[a, k, j])  # W = adj(R) / det R
        m.lift.add(m.W[a, k, j, 1] == -rxy / m.R_det[a, k, j])
        m.lift.add(m.W[a, k, j, 2] == rxx / m.R_det[a, k, j])


def _fused_information(m: pyo.ConcreteModel, window: Window, j: int, k: int) -> list[list[Any]]:
    r"""The fused information (10) :math:`S_{jk} = \sum_u \mathrm{counts}_{ukj} W_{ukj}` (2 × 2)
    of target ``j`` at sample ``k``."""
    total: list[list[Any]] = [[0.0, 0.0], [0.0, 0.0]]
    for a in range(window.n_uavs):
        w = m.counts[a, k, j]
        total[0][0] = total[0][0] + w * m.W[a, k, j, 0]
        total[0][1] = total[0][1] + w * m.W[a, k, j, 1]
        total[1][1] = total[1][1] + w * m.W[a, k, j, 2]
    total[1][0] = total[0][1]
    return total


def _update_10_14(m: pyo.ConcreteModel, window: Window) -> None:
    r"""The measurement update (10)–(14) as ``c10_14_update``: :math:`\Sigma^+ (Y^- + H^\top S H)
    = I` (bilinear), with :math:`S` the fused information, over the upper triangle only: as a
    linear map of the symmetric :math:`\Sigma^+` the ten upper entries have the product of the
    trailing principal minors of the (positive definite) posterior information as determinant, so
    they fix :math:`\Sigma^+` and the other six follow."""
    m.c10_14_update = pyo.ConstraintList()
    for j in m.J:
        for k in m.T1:
            s = _fused_information(m, window, j, k)
            for r, c in _UPPER:
                # Σ⁺ (Y⁻ + Hᵀ S H) = I
                expr = sum(sym(m.Sp, j, k, r, a)
                           * (sym(m.Ym, j, k, a, c) + (s[a][c] if a < 2 and c < 2 else 0.0))
                           for a in range(4))
                m.c10_14_update.add(expr == (1.0 if r == c else 0.0))


def assign_solution(m: pyo.ConcreteModel, window: Window, controls: np.ndarray,
                    options: FormulationOptions | None = None) -> None:
    """Set every variable of ``m`` to the values the evaluator implies for ``controls`` ``(U, H, 2)``.

    Used to warm-start a solver with a heuristic plan and, in the tests, to show that the model
    admits the evaluator's solution with the evaluator's objective.
    """
    from ...problem.objective import evaluate

    opt = options or FormulationOptions()
    ev = evaluate(window, controls)
    _assign_kinematics(m, controls, ev, opt)
    _assign_buildings_and_sight(m, window, ev, opt)
    _assign_lift(m, window, ev)
    _assign_covariances(m, window, ev)
    if hasattr(m, "Sig"):
        _assign_kalman_bucy(m, window, ev)


def _assign_kinematics(m: pyo.ConcreteModel, controls: np.ndarray, ev: Evaluation,
                       opt: FormulationOptions) -> None:
    """Controls ``S``, ``delta`` and the states ``x``, ``y``, ``theta`` of (2)–(6) from the
    evaluator's rollout (heading wrapped to [−π, π] in the literal heading form)."""
    c = np.asarray(controls, dtype=float)
    for a in m.U:
        for k in m.K:
            _set(m.S[a, k], c[a, k, 0])
            _set(m.delta[a, k], c[a, k, 1])
        for k in m.T:
            _set(m.x[a, k], ev.xy[0, a, k, 0])
            _set(m.y[a, k], ev.xy[0, a, k, 1])
            th = ev.heading[0, a, k]
            _set(m.theta[a, k], math.atan2(math.sin(th), math.cos(th)) if opt.heading == "literal" else th)


def _assign_buildings_and_sight(m: pyo.ConcreteModel, window: Window, ev: Evaluation,
                                opt: FormulationOptions) -> None:
    """At every UAV sample: the building binaries ``mu`` of (8)–(9) (outside the face it is
    furthest outside of), the comms ``link``, the line-of-sight binaries of (15)–(25) and the
    selection ``counts`` of (10) (the evaluator's ψ)."""
    faces = building_faces(window.buildings)
    los_faces = building_faces(window.buildings, window.los_margin_m)
    de, me = plucker(los_faces.edge_a, los_faces.edge_b)
    for a in m.U:
        z = window.uavs[a].altitude_m
        for k in m.T1:
            p = np.array([ev.xy[0, a, k, 0], ev.xy[0, a, k, 1], z])
            s_face = faces.normal @ p + faces.offset
            for h in range(len(window.buildings)):
                fs = np.flatnonzero(faces.building == h)
                outside = int(fs[np.argmax(s_face[fs])])
                for face in fs.tolist():
                    _set(m.mu[a, k, face], 0.0 if face == outside else 1.0)
            dz = window.uavs[a].altitude_m - window.uavs[0].altitude_m
            linked = a == 0 or not window.comm_limited or (
                np.sum((ev.xy[0, a, k] - ev.xy[0, 0, k]) ** 2) + dz * dz <= window.uavs[0].comm_radius_m ** 2)
            _set(m.link[a, k], float(linked))
            for j in m.J:
                _assign_sight(m, window, opt, (los_faces, de, me), (a, k, j), p)
                _set(m.counts[a, k, j], float(bool(ev.psi[0, a, k - 1, j])))


def _assign_sight(m: pyo.ConcreteModel, window: Window, opt: FormulationOptions,
                  los: tuple[Faces, np.ndarray, np.ndarray], index: tuple[int, int, int],
                  p: np.ndarray) -> None:
    """The line-of-sight binaries (15)–(25) ``phi_bar``, ``omega``, ``beta``, ``psi_bar`` and
    ``psi`` of ``index = (a, k, j)`` for the UAV at ``p`` (m); ``los`` are the grown faces and
    their edges' Plücker coordinates."""
    los_faces, de, me = los
    a, k, j = index
    t = window.predicted_xyz[j, k]
    clear = True
    for h in range(len(window.buildings)):
        building_clear = True
        for f_np in np.flatnonzero(los_faces.building == h):
            f = int(f_np)
            n_e = int(los_faces.edge_mask[f].sum())
            s_t = float(los_faces.normal[f] @ t + los_faces.offset[f])
            if opt.los == "segment" and s_t >= 0:
                continue  # fixed in the model
            agree = 0
            for e in range(n_e):
                g = -float((np.cross(t, de[f, e]) - me[f, e]) @ p + t @ me[f, e])
                _set(m.phi_bar[a, k, j, f, e], float(g >= 0))
                agree += g >= 0
            if opt.los == "segment":
                s = float(los_faces.normal[f] @ p + los_faces.offset[f])
                _set(m.omega[a, k, j, f], float(s >= 0))
                entered = agree == n_e and s >= 0
            else:
                entered = agree == n_e
            _set(m.beta[a, k, j, f], 0.0 if entered else 1.0)
            building_clear &= not entered
        _set(m.psi_bar[a, k, j, h], float(building_clear))
        clear &= building_clear
    _set(m.psi[a, k, j], float(clear))


def _assign_lift(m: pyo.ConcreteModel, window: Window, ev: Evaluation) -> None:
    """The lifted measurement variables ``q``, ``c2t``, ``s2t``, ``ecc`` and ``W`` = R⁻¹ at the
    evaluator's positions."""
    for (a, k, j) in m.q.index_set():
        u = window.uavs[a]
        t = window.predicted_xyz[j, k]
        dx, dy, dz = t[0] - ev.xy[0, a, k, 0], t[1] - ev.xy[0, a, k, 1], t[2] - u.altitude_m
        q = dx * dx + dy * dy + RHO2_FLOOR_M2
        lp4 = math.exp(-(u.radar.elevation_std_rad**2) / 2) ** 4
        _set(m.q[a, k, j], q)
        _set(m.c2t[a, k, j], (dx * dx - dy * dy) / q)
        _set(m.s2t[a, k, j], 2 * dx * dy / q)
        _set(m.ecc[a, k, j], 0.5 * (1.0 + lp4 * (q - dz * dz) / (q + dz * dz)))
        r_cov = expected_ground_covariance(np.array([*ev.xy[0, a, k], u.altitude_m]), t, u.radar)
        w_inv = np.linalg.inv(r_cov)
        for i, (rr, cc) in enumerate(((0, 0), (0, 1), (1, 1))):
            _set(m.W[a, k, j, i], w_inv[rr, cc])
        if hasattr(m, "R_det"):  # the explicit form
            _set(m.R_det[a, k, j], float(np.linalg.det(r_cov)))


def _assign_covariances(m: pyo.ConcreteModel, window: Window, ev: Evaluation) -> None:
    """Σ⁻ ``Sm``, Y⁻ ``Ym`` and Σ⁺ ``Sp`` of (10)–(14) from the evaluator's posteriors, and the
    determinants ``D`` of :func:`tighten` if the model has them."""
    phi, qd = window.transition
    cov = ev.cov[0]  # (H, J, 4, 4)
    for j in m.J:
        prev = np.asarray(window.track_cov[j])
        for k in m.T1:
            prior = phi @ prev @ phi.T + qd
            ym = np.linalg.inv(prior)
            for r, cc in _UPPER:  # symmetric matrices: the upper triangle is the variable
                if hasattr(m, "Sm"):  # the inverse form (the explicit one has expressions)
                    _set(m.Sm[j, k, r, cc], prior[r, cc])
                    _set(m.Ym[j, k, r, cc], ym[r, cc])
                _set(m.Sp[j, k, r, cc], cov[k - 1, j, r, cc])
            prev = cov[k - 1, j]
    if hasattr(m, "D"):
        for j in m.J:
            for k in m.T1:
                c = cov[k - 1, j]
                _set(m.D[j, k], c[0, 0] * c[1, 1] - c[0, 1] ** 2)
    if hasattr(m, "K_den"):
        for j in m.J:
            for k in m.T1:
                _set(m.K_den[j, k], pyo.value(m.K_den_expr[j, k]))


def _assign_kalman_bucy(m: pyo.ConcreteModel, window: Window, ev: Evaluation) -> None:
    """``Sig`` and ``dSig`` of :func:`_kalman_bucy_block` at every collocation time: the exact
    flow from the evaluator's covariance at the step's start with the step's information rate
    (the collocation equations then hold to the scheme's error)."""
    from ...estimation.tracking import cv_continuous_noise, kalman_bucy_covariance, kalman_bucy_rhs
    from ...problem.objective import sight_and_fused_information

    _, info = sight_and_fused_information(window, ev.xy[:1])
    q_bar = cv_continuous_noise(window.process_noise_psd)
    dt = float(window.dt_s)
    for j in m.J:
        prev = np.asarray(window.track_cov[j], dtype=float)
        for k in m.T1:
            rate = np.zeros((4, 4))
            rate[:2, :2] = info[0, k - 1, j] / dt
            for t in m.tau:
                p = kalman_bucy_covariance(prev, t * dt, q_bar, rate, substeps=4) if t > 0 else prev
                dp = dt * kalman_bucy_rhs(p, q_bar, rate)
                for r, c in _UPPER:
                    _set(m.Sig[j, k, r, c, t], p[r, c])
                    if t > 0:
                        _set(m.dSig[j, k, r, c, t], dp[r, c])
            prev = ev.cov[0, k - 1, j]


def _set(var: Any, value: float) -> None:
    if not var.fixed:
        var.set_value(float(value), skip_validation=True)


def max_violation(m: pyo.ConcreteModel, relative: bool = True) -> tuple[float, str]:
    """Largest constraint violation of the model's current values (relative to the size of the
    constraint's terms if ``relative``) and the name of the constraint where it occurs."""
    worst, name = 0.0, ""
    for con in m.component_data_objects(pyo.Constraint, active=True):
        body = pyo.value(con.body, exception=False)
        if body is None:
            return math.inf, con.name
        v = 0.0
        if con.has_lb():
            v = max(v, pyo.value(con.lower) - body)
        if con.has_ub():
            v = max(v, body - pyo.value(con.upper))
        if relative:
            v /= 1.0 + abs(body)
        if v > worst:
            worst, name = v, con.name
    return worst, name
