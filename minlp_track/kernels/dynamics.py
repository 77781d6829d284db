r"""Compiled exact-arc kinematics (2)–(4) and the terminal loiter check; the maths is in
:mod:`minlp_track.world.dynamics`, whose public functions call these kernels.

Over one step the control (speed S, heading change δ) is held; after a fraction f of the step
the UAV has moved by the chord :math:`S\Delta t f\,\mathrm{sinc}(f\delta/2)` along the heading
:math:`\theta + f\delta/2`.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ._jit import inline, jit
from .geometry import footprint_distance


@inline
def sinc(u: float) -> float:
    """:math:`\\sin(u)/u`, 1 at 0."""
    if u == 0.0:
        return 1.0
    return math.sin(u) / u


@inline
def arc_offset(heading: float, speed: float, dheading: float, dt: float,
               fraction: float) -> tuple[float, float]:
    """Displacement after ``fraction`` of a step along the exact arc."""
    dh = dheading * fraction
    chord = speed * dt * fraction * sinc(dh / 2.0)
    mid = heading + dh / 2.0
    return chord * math.cos(mid), chord * math.sin(mid)


@jit
def arc_offsets(heading: NDArray[np.float64], speed: NDArray[np.float64],
                dheading: NDArray[np.float64], dt: float,
                fraction: NDArray[np.float64]) -> NDArray[np.float64]:
    """:func:`arc_offset` elementwise over flat arrays ``(N,)`` → ``(N, 2)``."""
    out = np.empty((heading.shape[0], 2))
    for i in range(heading.shape[0]):
        out[i, 0], out[i, 1] = arc_offset(heading[i], speed[i], dheading[i], dt, fraction[i])
    return out


@inline
def rollout_row(x0: float, y0: float, th0: float, speed: NDArray[np.float64],
                dheading: NDArray[np.float64], dt: float, xy: NDArray[np.float64],
                th: NDArray[np.float64]) -> None:
    """Positions ``xy (H+1, 2)`` and headings ``th (H+1,)`` from controls ``(H,)`` each."""
    x, y, t = x0, y0, th0
    xy[0, 0], xy[0, 1], th[0] = x, y, t
    for i in range(speed.shape[0]):
        ox, oy = arc_offset(t, speed[i], dheading[i], dt, 1.0)
        x += ox
        y += oy
        t += dheading[i]
        xy[i + 1, 0], xy[i + 1, 1], th[i + 1] = x, y, t


@jit
def rollout_rows(xy0: NDArray[np.float64], th0: NDArray[np.float64], speed: NDArray[np.float64],
                 dheading: NDArray[np.float64], dt: float) -> tuple[
                     NDArray[np.float64], NDArray[np.float64]]:
    """:func:`rollout_row` for rows ``(N, H)`` of controls from starts ``xy0 (N, 2), th0 (N,)``."""
    n, n_h = speed.shape
    xy = np.empty((n, n_h + 1, 2))
    th = np.empty((n, n_h + 1))
    for i in range(n):
        rollout_row(xy0[i, 0], xy0[i, 1], th0[i], speed[i], dheading[i], dt, xy[i], th[i])
    return xy, th


@inline
def loiter_one(x: float, y: float, heading: float, speed: float, turn: float, dt: float,
               tall: NDArray[np.bool_], v: NDArray[np.float64], e: NDArray[np.float64],
               len2: NDArray[np.float64], nrm: NDArray[np.float64], off: NDArray[np.float64],
               area: NDArray[np.float64], has_area: bool) -> tuple[float, float]:
    """How far from clear the left and right loiter circles from one state are (m): the circle of
    radius :math:`\\rho = S\\Delta t/\\delta` tangent to the heading; per circle, the sum over the
    ``tall`` packed (grown) footprints of how far it reaches into them, plus how far it leaves
    ``area (2, 2)``."""
    rho = speed * dt / turn
    lx, ly = -math.sin(heading) * rho, math.cos(heading) * rho
    out0 = 0.0
    out1 = 0.0
    for side in range(2):
        sgn = 1.0 if side == 0 else -1.0
        cx, cy = x + sgn * lx, y + sgn * ly
        total = 0.0
        for h in range(v.shape[0]):
            if tall[h]:
                total += max(0.0, rho - footprint_distance(cx, cy, h, v, e, len2, nrm, off))
        if has_area:
            worst = 0.0
            worst = max(worst, area[0, 0] - (cx - rho), (cx + rho) - area[1, 0])
            worst = max(worst, area[0, 1] - (cy - rho), (cy + rho) - area[1, 1])
            total += worst
        if side == 0:
            out0 = total
        else:
            out1 = total
    return out0, out1


@jit
def loiter_rows(xy: NDArray[np.float64], heading: NDArray[np.float64], speed: NDArray[np.float64],
                turn: NDArray[np.float64], dt: float, tall: NDArray[np.bool_], v: NDArray[np.float64],
                e: NDArray[np.float64], len2: NDArray[np.float64], nrm: NDArray[np.float64],
                off: NDArray[np.float64], area: NDArray[np.float64], has_area: bool) -> NDArray[np.float64]:
    """``(N, 2)``: :func:`loiter_one` for flat states; ``tall (N, n_buildings)``."""
    out = np.empty((xy.shape[0], 2))
    for i in range(xy.shape[0]):
        out[i, 0], out[i, 1] = loiter_one(xy[i, 0], xy[i, 1], heading[i], speed[i], turn[i], dt,
                                          tall[i], v, e, len2, nrm, off, area, has_area)
    return out
