r"""The second-order box bound of the branch and bound: a tangent plane of the objective in the
information, and a centred form of the information's direction-weighted sum in the controls.

The argument (written out in :mod:`minlp_track.exact.branch_bound`, "The tangent bound") in short:

1. *Objective (1) is convex in the fused information.* With :math:`Y^+_k` the posterior
   information of a target at step k, :math:`Y^+_k = h(Y^+_{k-1}) + E S_k E^\top` where
   :math:`h(Y) = (\Phi Y^{-1}\Phi^\top + Q)^{-1} = Q^{-1} - Q^{-1}\Phi(Y + \Phi^\top Q^{-1}\Phi)^{-1}
   \Phi^\top Q^{-1}` is operator concave and increasing, so every :math:`Y^+_k` is operator concave
   in :math:`S = (S_1, \dots, S_H)`; :math:`|\Sigma^+_k| = \exp(-\log\det Y^+_k)` (and the position
   block's :math:`\exp(-\log\det(Y^+_k/Y^+_{k,vv}))`, a Schur complement, also concave) is convex
   decreasing composed with concave, hence convex. So for any information sequence
   :math:`S^\circ` (here the box centre's, as if it saw every target the box may see:
   :func:`reference_information`), every plan u satisfies
   :math:`F(u) \ge F(S^\circ) - \sum_{jk}\langle W_{jk}, S_{jk}(u) - S^\circ_{jk}\rangle` with
   :math:`W_{jk} = -\partial F/\partial S_{jk}(S^\circ) \succeq 0`, by the adjoint recursion
   (:func:`adjoint_weights`).
2. *The weighted information is a sum of smooth scalar functions of the positions.*
   :math:`\sum_{jk}\langle W_{jk}, S_{jk}(u)\rangle \le \sum_{ak} G_{ak}(p_{ak}(u))` with
   :math:`G_{ak}(p) = \sum_{j\in V_{ak}} g(t_{jk} - p)`, :math:`g(d) = \langle W, R^{-1}(d)\rangle
   = \operatorname{tr}W\,B(x) - \varphi(x)\,d^\top W d`, :math:`x = |d|^2 + \varepsilon`,
   :math:`B = 1/\alpha`, :math:`\varphi = \beta/(\alpha a)` (:math:`R = \alpha I + \beta dd^\top`,
   radial variance :math:`a = \alpha + \beta(x - \varepsilon)`), and :math:`V_{ak}` the targets
   the box's disc may see (ψ ≤ 1, and :math:`g \ge 0`).
3. *Taylor in the positions:* :math:`G(p) \le G(p_c) + \nabla G(p_c)\cdot(p - p_c) + \tfrac12
   \Lambda^+ |p - p_c|^2`, :math:`\Lambda^+` the positive part of a bound on the Hessian's largest
   eigenvalue over the disc: interval arithmetic on its entries (:func:`hessian_entries`) from
   intervals of :math:`B', B'', \varphi, \varphi', \varphi''` over the disc's range interval (each
   building block is monotone in x, so its interval is exact at the end points, and no block is a
   difference of large terms), summed over the targets, then :func:`largest_eigenvalue_bound`.
4. *Centred form in the controls* of the linear part :math:`D(u) = \sum_{ak} v_{ak}\cdot p_{ak}(u)`:
   :math:`D(u) - D(c) \le \sum_q |\partial_q D(c)|\,h_q + \tfrac12 \sum_{qq'} M_{qq'} h_q h_{q'}`,
   with h the box's half-widths and :math:`M_{qq'}` bounds on the second derivatives of the exact
   arcs' chords over the box (:func:`linear_part_bound`).

Altogether, since :math:`\sum_{jk}\langle W_{jk}, S^\circ_{jk}\rangle = \sum_{ak} G_{ak}(p_{ak}(c))`,
:math:`F(u) \ge F(S^\circ) - \sum_a(\text{first} + \text{second order}) -
\sum_{ak}\tfrac12\Lambda_{ak}\rho_{ak}^2`, :math:`\rho_{ak}` a bound on :math:`|p_{ak}(u) -
p_{ak}(c)|`. Where line of sight is decided in the box, :math:`S^\circ` is the centre plan's own
information and the bound's error is of second order in the box's width: the first-order terms
are exact at the centre.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ..core.constants import RHO2_FLOOR_M2
from ._jit import inline, jit
from .dynamics import rollout_row, sinc
from .kalman import det4, objective_one, propagate_one
from .sensing import covariance_entries
from .window import add_information

# sup |d/dδ sinc(δ/2)| = sup|sinc'|/2 (sup|sinc'| = 0.4362 at 2.08), sup|d²/dδ² sinc(δ/2)| = 1/12
_SINC1 = 0.2182
_SINC2 = 1.0 / 12.0
_MIXED = math.sqrt(_SINC1 ** 2 + 0.25)  # |σ' e + σ/2 e⊥| ≤ this
_SAME = math.sqrt((_SINC2 + 0.25) ** 2 + _SINC1 ** 2)  # |(σ'' - σ/4) e + σ' e⊥| ≤ this


# ---------------------------------------------------------------------------------------------
# interval arithmetic on (lo, hi) pairs
# ---------------------------------------------------------------------------------------------


@inline
def _mul(a0: float, a1: float, b0: float, b1: float) -> tuple[float, float]:
    p, q, r, s = a0 * b0, a0 * b1, a1 * b0, a1 * b1
    return min(min(p, q), min(r, s)), max(max(p, q), max(r, s))


@inline
def _div_pos(a0: float, a1: float, b0: float, b1: float) -> tuple[float, float]:
    """a / b for an interval b > 0."""
    return _mul(a0, a1, 1.0 / b1, 1.0 / b0)


# ---------------------------------------------------------------------------------------------
# the converted covariance as R = alpha I + beta d d^T, and derivatives in x = |d|^2 + eps
# ---------------------------------------------------------------------------------------------


@inline
def _blocks(x0: float, x1: float, dz2: float, k: float, l4: float, lp4: float, sr2: float,
            kappa: float) -> tuple[float, ...]:
    r"""Intervals over :math:`x \in [x_0, x_1]` of :math:`\alpha, \alpha', \alpha''`,
    :math:`\beta, \beta', \beta''`, :math:`a, a', a''` (18 numbers, lo/hi pairs). Every block is
    monotone in x; see the module docstring for what each is."""
    eps = RHO2_FLOOR_M2
    D = dz2
    # 1/(x + D) and 1/x: decreasing
    i1_0, i1_1 = 1.0 / (x1 + D), 1.0 / (x0 + D)
    ix_0, ix_1 = 1.0 / x1, 1.0 / x0
    # e = E cos^2(phi) = (1 + lp4) / 2 - lp4 D / (x + D), increasing, and its derivatives
    e0, e1 = 0.5 * (1.0 + lp4) - lp4 * D * i1_1, 0.5 * (1.0 + lp4) - lp4 * D * i1_0
    de0, de1 = lp4 * D * i1_0 ** 2, lp4 * D * i1_1 ** 2
    dde0, dde1 = -2.0 * lp4 * D * i1_1 ** 3, -2.0 * lp4 * D * i1_0 ** 3
    w0, w1 = x0 + D + sr2, x1 + D + sr2
    s0, s1 = w0 * e0, w1 * e1  # s = w e: both positive increasing
    t0, t1 = _mul(w0, w1, de0, de1)
    ds0, ds1 = e0 + t0, e1 + t1
    t0, t1 = _mul(w0, w1, dde0, dde1)
    dds0, dds1 = 2.0 * de0 + t0, 2.0 * de1 + t1
    # m = (1 - l4) + l4 eps / x: decreasing
    m0, m1 = (1.0 - l4) + l4 * eps * ix_0, (1.0 - l4) + l4 * eps * ix_1
    dm0, dm1 = -l4 * eps * ix_1 ** 2, -l4 * eps * ix_0 ** 2
    ddm0, ddm1 = 2.0 * l4 * eps * ix_0 ** 3, 2.0 * l4 * eps * ix_1 ** 3
    # alpha = s m / 2 (tangential variance), alpha' = (s' m + s m') / 2, alpha''
    al0, al1 = _mul(s0, s1, m0, m1)
    al0, al1 = 0.5 * al0, 0.5 * al1
    p0, p1 = _mul(ds0, ds1, m0, m1)
    q0, q1 = _mul(s0, s1, dm0, dm1)
    dal0, dal1 = 0.5 * (p0 + q0), 0.5 * (p1 + q1)
    p0, p1 = _mul(dds0, dds1, m0, m1)
    q0, q1 = _mul(ds0, ds1, dm0, dm1)
    r0, r1 = _mul(s0, s1, ddm0, ddm1)
    ddal0, ddal1 = 0.5 * (p0 + 2.0 * q0 + r0), 0.5 * (p1 + 2.0 * q1 + r1)
    # beta = k + l4 s / x = k' + l4/2 ((1 + lp4) sr2/(x + D) + (1 - lp4) D f1 / x), decreasing;
    # f1 = 1 + sr2 / (x + D), f2 = (1 + lp4) + (1 - lp4) D / x, s / x = f1 f2 / 2
    kk = k + 0.5 * l4 * (1.0 + lp4)
    f1_0, f1_1 = 1.0 + sr2 * i1_0, 1.0 + sr2 * i1_1
    df1_0, df1_1 = -sr2 * i1_1 ** 2, -sr2 * i1_0 ** 2
    ddf1_0, ddf1_1 = 2.0 * sr2 * i1_0 ** 3, 2.0 * sr2 * i1_1 ** 3
    f2_0, f2_1 = (1.0 + lp4) + (1.0 - lp4) * D * ix_0, (1.0 + lp4) + (1.0 - lp4) * D * ix_1
    df2_0, df2_1 = -(1.0 - lp4) * D * ix_1 ** 2, -(1.0 - lp4) * D * ix_0 ** 2
    ddf2_0, ddf2_1 = 2.0 * (1.0 - lp4) * D * ix_0 ** 3, 2.0 * (1.0 - lp4) * D * ix_1 ** 3
    be0 = kk + 0.5 * l4 * ((1.0 + lp4) * sr2 * i1_0 + (1.0 - lp4) * D * f1_0 * ix_0)
    be1 = kk + 0.5 * l4 * ((1.0 + lp4) * sr2 * i1_1 + (1.0 - lp4) * D * f1_1 * ix_1)
    p0, p1 = _mul(df1_0, df1_1, f2_0, f2_1)
    q0, q1 = _mul(f1_0, f1_1, df2_0, df2_1)
    dbe0, dbe1 = 0.5 * l4 * (p0 + q0), 0.5 * l4 * (p1 + q1)
    p0, p1 = _mul(ddf1_0, ddf1_1, f2_0, f2_1)
    q0, q1 = _mul(df1_0, df1_1, df2_0, df2_1)
    r0, r1 = _mul(f1_0, f1_1, ddf2_0, ddf2_1)
    ddbe0, ddbe1 = 0.5 * l4 * (p0 + 2.0 * q0 + r0), 0.5 * l4 * (p1 + 2.0 * q1 + r1)
    # a = kappa x + c1 + c0 / x + sr2/4 g1 g2 (radial variance), increasing;
    # g1 = (1 + lp4) - 2 lp4 D / (x + D), g2 = (1 + l4) - l4 eps / x
    c1 = 0.25 * (1.0 - lp4) * D * (1.0 + l4) - 0.25 * (1.0 + lp4) * l4 * eps - k * eps
    c0 = -0.25 * (1.0 - lp4) * D * l4 * eps
    g1_0, g1_1 = 2.0 * e0, 2.0 * e1
    dg1_0, dg1_1 = 2.0 * de0, 2.0 * de1
    ddg1_0, ddg1_1 = 2.0 * dde0, 2.0 * dde1
    g2_0, g2_1 = (1.0 + l4) - l4 * eps * ix_1, (1.0 + l4) - l4 * eps * ix_0
    dg2_0, dg2_1 = l4 * eps * ix_0 ** 2, l4 * eps * ix_1 ** 2
    ddg2_0, ddg2_1 = -2.0 * l4 * eps * ix_1 ** 3, -2.0 * l4 * eps * ix_0 ** 3
    ra0 = kappa * x0 + c1 + c0 * ix_1 + 0.25 * sr2 * g1_0 * g2_0
    ra1 = kappa * x1 + c1 + c0 * ix_0 + 0.25 * sr2 * g1_1 * g2_1
    p0, p1 = _mul(dg1_0, dg1_1, g2_0, g2_1)
    q0, q1 = _mul(g1_0, g1_1, dg2_0, dg2_1)
    dra0 = kappa - c0 * ix_0 ** 2 + 0.25 * sr2 * (p0 + q0)
    dra1 = kappa - c0 * ix_1 ** 2 + 0.25 * sr2 * (p1 + q1)
    p0, p1 = _mul(ddg1_0, ddg1_1, g2_0, g2_1)
    q0, q1 = _mul(dg1_0, dg1_1, dg2_0, dg2_1)
    r0, r1 = _mul(g1_0, g1_1, ddg2_0, ddg2_1)
    ddra0 = 2.0 * c0 * ix_1 ** 3 + 0.25 * sr2 * (p0 + 2.0 * q0 + r0)
    ddra1 = 2.0 * c0 * ix_0 ** 3 + 0.25 * sr2 * (p1 + 2.0 * q1 + r1)
    return (al0, al1, dal0, dal1, ddal0, ddal1, be0, be1, dbe0, dbe1, ddbe0, ddbe1,
            ra0, ra1, dra0, dra1, ddra0, ddra1)


@inline
def _derivatives(x0: float, x1: float, dz2: float, rc: NDArray[np.float64], a: int) -> tuple[float, ...]:
    r"""Intervals over :math:`x \in [x_0, x_1]` of :math:`B', B'', \varphi, \varphi', \varphi''`
    (:math:`B = 1/\alpha`, :math:`\varphi = \beta/(\alpha a)`), 10 numbers; UAV a's radar
    constants ``rc[a]`` (columns of :mod:`minlp_track.kernels.box`: k, λθ⁴, λφ⁴, σr², κ)."""
    (al0, al1, dal0, dal1, ddal0, ddal1, be0, be1, dbe0, dbe1, ddbe0, ddbe1,
     ra0, ra1, dra0, dra1, ddra0, ddra1) = _blocks(x0, x1, dz2, rc[a, 0], rc[a, 1], rc[a, 2], rc[a, 3],
                                                   rc[a, 4])
    # B' = -alpha' / alpha^2, B'' = (2 alpha'^2 - alpha alpha'') / alpha^3
    sq0, sq1 = al0 * al0, al1 * al1
    db0, db1 = _div_pos(-dal1, -dal0, sq0, sq1)
    t0, t1 = _mul(dal0, dal1, dal0, dal1)
    u0, u1 = _mul(al0, al1, ddal0, ddal1)
    ddb0, ddb1 = _div_pos(2.0 * t0 - u1, 2.0 * t1 - u0, sq0 * al0, sq1 * al1)
    # P = alpha a, P' = alpha' a + alpha a', P'' = alpha'' a + 2 alpha' a' + alpha a''
    pp0, pp1 = al0 * ra0, al1 * ra1
    t0, t1 = _mul(dal0, dal1, ra0, ra1)
    u0, u1 = _mul(al0, al1, dra0, dra1)
    dp0, dp1 = t0 + u0, t1 + u1
    t0, t1 = _mul(ddal0, ddal1, ra0, ra1)
    u0, u1 = _mul(dal0, dal1, dra0, dra1)
    v0, v1 = _mul(al0, al1, ddra0, ddra1)
    ddp0, ddp1 = t0 + 2.0 * u0 + v0, t1 + 2.0 * u1 + v1
    # phi = beta / P; N = beta' P - beta P'; phi' = N / P^2; phi'' = (beta'' P - beta P'')/P^2 - 2 P' N / P^3
    ph0, ph1 = _div_pos(be0, be1, pp0, pp1)
    t0, t1 = _mul(dbe0, dbe1, pp0, pp1)
    u0, u1 = _mul(be0, be1, dp0, dp1)
    n0, n1 = t0 - u1, t1 - u0
    p2_0, p2_1 = pp0 * pp0, pp1 * pp1
    dph0, dph1 = _div_pos(n0, n1, p2_0, p2_1)
    t0, t1 = _mul(ddbe0, ddbe1, pp0, pp1)
    u0, u1 = _mul(be0, be1, ddp0, ddp1)
    w0, w1 = _div_pos(t0 - u1, t1 - u0, p2_0, p2_1)
    t0, t1 = _mul(dp0, dp1, n0, n1)
    z0, z1 = _div_pos(t0, t1, p2_0 * pp0, p2_1 * pp1)
    ddph0, ddph1 = w0 - 2.0 * z1, w1 - 2.0 * z0
    return db0, db1, ddb0, ddb1, ph0, ph1, dph0, dph1, ddph0, ddph1


@inline
def _add(a0: float, a1: float, b0: float, b1: float) -> tuple[float, float]:
    return a0 + b0, a1 + b1


@inline
def _scaled(c: float, a0: float, a1: float) -> tuple[float, float]:
    """c times an interval."""
    return (c * a0, c * a1) if c >= 0 else (c * a1, c * a0)


@inline
def _square(a0: float, a1: float) -> tuple[float, float]:
    if a0 <= 0.0 <= a1:
        return 0.0, max(a0 * a0, a1 * a1)
    return min(a0 * a0, a1 * a1), max(a0 * a0, a1 * a1)


@inline
def hessian_entries(dx0: float, dx1: float, dy0: float, dy1: float, y0: float, y1: float, dz2: float,
                    w00: float, w01: float, w11: float, rc: NDArray[np.float64],
                    a: int) -> tuple[float, ...]:
    r"""Intervals ``(h00, h01, h11)`` (lo/hi pairs) holding the entries of the Hessian of
    :math:`g(d) = \langle W, R^{-1}(d)\rangle` for every d in the box ``[dx0, dx1] × [dy0, dy1]``
    with :math:`|d|^2 \in [y_0, y_1]`:
    :math:`\nabla^2 g = 2\operatorname{tr}W\,(B'I + 2B''dd^\top) - 2\varphi'qI - 4\varphi''q\,dd^\top
    - 4\varphi'(d\,(Wd)^\top + (Wd)\,d^\top) - 2\varphi W`, :math:`q = d^\top W d`."""
    eps = RHO2_FLOOR_M2
    db0, db1, ddb0, ddb1, ph0, ph1, dph0, dph1, ddph0, ddph1 = _derivatives(y0 + eps, y1 + eps, dz2, rc, a)
    tr = w00 + w11
    xx0, xx1 = _square(dx0, dx1)
    yy0, yy1 = _square(dy0, dy1)
    xy0, xy1 = _mul(dx0, dx1, dy0, dy1)
    # q = w00 dx^2 + 2 w01 dx dy + w11 dy^2, at least 0 (W is positive semidefinite)
    t0, t1 = _add(*_scaled(w00, xx0, xx1), *_scaled(2.0 * w01, xy0, xy1))
    q0, q1 = _add(t0, t1, *_scaled(w11, yy0, yy1))
    q0 = max(q0, 0.0)
    # W d
    ux0, ux1 = _add(*_scaled(w00, dx0, dx1), *_scaled(w01, dy0, dy1))
    uy0, uy1 = _add(*_scaled(w01, dx0, dx1), *_scaled(w11, dy0, dy1))
    # the isotropic part 2 tr W B' - 2 phi' q, and the dd^T coefficient 4 tr W B'' - 4 phi'' q
    i0, i1 = _scaled(2.0 * tr, db0, db1)
    t0, t1 = _mul(dph0, dph1, q0, q1)
    iso0, iso1 = i0 - 2.0 * t1, i1 - 2.0 * t0
    i0, i1 = _scaled(4.0 * tr, ddb0, ddb1)
    t0, t1 = _mul(ddph0, ddph1, q0, q1)
    dd0, dd1 = i0 - 4.0 * t1, i1 - 4.0 * t0
    # rows (0,0), (0,1), (1,1): iso * I + dd * (d d^T) - 4 phi' (d (Wd)^T + (Wd) d^T) - 2 phi W
    s0, s1 = _mul(dx0, dx1, ux0, ux1)
    h00 = _entry(iso0, iso1, dd0, dd1, xx0, xx1, 2.0 * s0, 2.0 * s1, dph0, dph1, ph0, ph1, w00)
    p0, p1 = _mul(dx0, dx1, uy0, uy1)
    r0, r1 = _mul(dy0, dy1, ux0, ux1)
    h01 = _entry(0.0, 0.0, dd0, dd1, xy0, xy1, p0 + r0, p1 + r1, dph0, dph1, ph0, ph1, w01)
    s0, s1 = _mul(dy0, dy1, uy0, uy1)
    h11 = _entry(iso0, iso1, dd0, dd1, yy0, yy1, 2.0 * s0, 2.0 * s1, dph0, dph1, ph0, ph1, w11)
    return h00[0], h00[1], h01[0], h01[1], h11[0], h11[1]


@inline
def _entry(e0: float, e1: float, dd0: float, dd1: float, m0: float, m1: float, s0: float, s1: float,
           dph0: float, dph1: float, ph0: float, ph1: float, wr: float) -> tuple[float, float]:
    """One Hessian entry's interval: ``e + dd m - 4 phi' s - 2 phi w`` (intervals e, dd, m, s, phi',
    phi; w a number)."""
    t0, t1 = _mul(dd0, dd1, m0, m1)
    v0, v1 = _mul(dph0, dph1, s0, s1)
    z0, z1 = _scaled(-2.0 * wr, ph0, ph1)
    return e0 + t0 - 4.0 * v1 + z0, e1 + t1 - 4.0 * v0 + z1


@inline
def largest_eigenvalue_bound(h00_0: float, h00_1: float, h01_0: float, h01_1: float, h11_0: float,
                             h11_1: float) -> float:
    r"""An upper bound on the largest eigenvalue of every symmetric 2×2 matrix whose entries lie in
    the intervals: :math:`\lambda_{max} = (a+c)/2 + \sqrt{((a-c)/2)^2 + b^2}`, each part at its
    largest."""
    mean = 0.5 * (h00_1 + h11_1)
    diff = 0.5 * max(abs(h00_1 - h11_0), abs(h00_0 - h11_1))
    off = max(abs(h01_0), abs(h01_1))
    return mean + math.sqrt(diff * diff + off * off)


@inline
def weighted_information(dx: float, dy: float, dz: float, w00: float, w01: float, w11: float,
                         rc: NDArray[np.float64], a: int) -> tuple[float, float, float]:
    r""":math:`g(d) = \langle W, R^{-1}(d)\rangle` at one offset d (target minus UAV; R the
    evaluator's :func:`minlp_track.world.sensing.covariance_entries`) and its gradient in d,
    :math:`\nabla g = 2(\operatorname{tr}W\,B' - \varphi' q)\,d - 2\varphi\,W d`."""
    rxx, rxy, ryy = covariance_entries(dx, dy, dz, rc[a, 0], rc[a, 1], rc[a, 2], rc[a, 3])
    det = rxx * ryy - rxy * rxy
    g = (w00 * ryy - 2.0 * w01 * rxy + w11 * rxx) / det
    x = dx * dx + dy * dy + RHO2_FLOOR_M2
    db0, _, _, _, ph0, _, dph0, _, _, _ = _derivatives(x, x, dz * dz, rc, a)
    wd0, wd1 = w00 * dx + w01 * dy, w01 * dx + w11 * dy
    q = dx * wd0 + dy * wd1
    radial = 2.0 * ((w00 + w11) * db0 - dph0 * q)
    return g, radial * dx - 2.0 * ph0 * wd0, radial * dy - 2.0 * ph0 * wd1


# ---------------------------------------------------------------------------------------------
# point 1: the tangent plane's weights, by the adjoint of the Kalman recursion
# ---------------------------------------------------------------------------------------------


@inline
def _cholesky_solve4(a: NDArray[np.float64], b: NDArray[np.float64], chol: NDArray[np.float64]) -> None:
    """``b ← a⁻¹ b`` in place for a symmetric positive definite 4×4 ``a`` (its Cholesky factor goes
    to ``chol``)."""
    for r in range(4):
        for c in range(r + 1):
            t = a[r, c]
            for m in range(c):
                t -= chol[r, m] * chol[c, m]
            chol[r, c] = math.sqrt(t) if r == c else t / chol[c, c]
    for col in range(b.shape[1]):
        for r in range(4):  # forward: L y = b
            t = b[r, col]
            for m in range(r):
                t -= chol[r, m] * b[m, col]
            b[r, col] = t / chol[r, r]
        for r in range(3, -1, -1):  # back: L^T x = y
            t = b[r, col]
            for m in range(r + 1, 4):
                t -= chol[m, r] * b[m, col]
            b[r, col] = t / chol[r, r]


@inline
def _mul4(a: NDArray[np.float64], b: NDArray[np.float64], out: NDArray[np.float64],
          a_transposed: bool) -> None:
    """``out ← a b`` (or ``aᵀ b``) for 4×4 arrays."""
    for r in range(4):
        for c in range(4):
            t = 0.0
            for m in range(4):
                t += (a[m, r] if a_transposed else a[r, m]) * b[m, c]
            out[r, c] = t


@inline
def _carry_back(g: NDArray[np.float64], s: NDArray[np.float64], phi: NDArray[np.float64],
                qd: NDArray[np.float64], scratch: NDArray[np.float64]) -> None:
    r"""``g ← Kᵀ g K`` with :math:`K = (\Phi s\Phi^\top + Q)^{-1}\Phi s`: the gradient in the next
    step's prior information carried back to this step's posterior ``s``."""
    prior, kk, chol, tmp = scratch[1], scratch[2], scratch[3], scratch[4]
    _mul4(phi, s, kk, False)
    for r in range(4):
        for c in range(4):
            t = qd[r, c]
            for m in range(4):
                t += kk[r, m] * phi[c, m]
            prior[r, c] = t
    _cholesky_solve4(prior, kk, chol)
    _mul4(g, kk, tmp, False)
    _mul4(kk, tmp, g, True)


@inline
def _add_direct(g: NDArray[np.float64], s: NDArray[np.float64], scale: float, full: bool) -> None:
    r"""``g += D`` with :math:`D = \partial(\text{scale}\,|\Sigma|)/\partial Y` at the posterior
    ``s``: :math:`-\text{scale}\,|s|\,s` (full state) or :math:`-\text{scale}\,|P|\,sEP^{-1}E^\top s`
    (position block P)."""
    if full:
        d = scale * det4(s)
        for r in range(4):
            for c in range(4):
                g[r, c] -= d * s[r, c]
        return
    pdet = s[0, 0] * s[1, 1] - s[0, 1] * s[1, 0]
    i00, i01, i11 = s[1, 1] / pdet, -s[0, 1] / pdet, s[0, 0] / pdet
    for r in range(4):
        for c in range(4):
            g[r, c] -= scale * pdet * (s[r, 0] * (i00 * s[0, c] + i01 * s[1, c])
                                       + s[r, 1] * (i01 * s[0, c] + i11 * s[1, c]))


@inline
def adjoint_weights(phi: NDArray[np.float64], qd: NDArray[np.float64], cov: NDArray[np.float64],
                    gamma: NDArray[np.float64], dt: float, full: bool, w: NDArray[np.float64],
                    scratch: NDArray[np.float64]) -> None:
    r"""``w (H, J, 2, 2)`` ← :math:`W_{jk} = -\partial F/\partial S_{jk}` at the posterior
    covariances ``cov (H, J, 4, 4)`` of an information sequence (``scratch (5, 4, 4)``). With
    :math:`\bar G_k = \partial F/\partial Y^+_k`: :math:`\bar G_k = D_k + K_k^\top \bar G_{k+1}
    K_k`, :math:`K_k = (\Sigma^-_{k+1})^{-1}\Phi\Sigma^+_k` (:func:`_carry_back`), :math:`D_k`
    the derivative of step k's own term (:func:`_add_direct`); :math:`W_{jk} = -E^\top\bar G_k E`."""
    n_h, n_j = cov.shape[0], cov.shape[1]
    g = scratch[0]
    for j in range(n_j):
        g[:, :] = 0.0
        for k in range(n_h - 1, -1, -1):
            if k < n_h - 1:
                _carry_back(g, cov[k, j], phi, qd, scratch)
            _add_direct(g, cov[k, j], dt * gamma[j, k], full)
            w[k, j, 0, 0] = -g[0, 0]
            w[k, j, 0, 1] = -0.5 * (g[0, 1] + g[1, 0])
            w[k, j, 1, 0] = w[k, j, 0, 1]
            w[k, j, 1, 1] = -g[1, 1]


# ---------------------------------------------------------------------------------------------
# point 4: the centred form of the linear part in one UAV's controls
# ---------------------------------------------------------------------------------------------


@inline
def linear_part_bound(centre: NDArray[np.float64], half: NDArray[np.float64], hi_speed: NDArray[np.float64],
                      th0: float, dt: float, vsum: NDArray[np.float64],
                      score: NDArray[np.float64]) -> tuple[float, float]:
    r"""A bound on :math:`\max_u D(u) - D(c)` over one UAV's box (centre ``centre (H, 2)``,
    half-widths ``half (H, 2)``, largest speeds ``hi_speed (H,)``) for
    :math:`D(u) = \sum_i V_i\cdot \ell_i(u)`, :math:`\ell_i = S_i\Delta t\,\sigma(\delta_i)
    e(\varphi_i)` the chord of step i (``vsum (H, 2)``: :math:`V_i = \sum_{k \ge i} v_k`):
    the first-order terms at the centre and half the second derivatives' bounds, returned
    apart ``(first, second)``. Each term is
    also added to ``score (H, 2)`` at the controls it involves (a pair's term, half to each): how
    much of the bound's spread each control's interval causes, which the search splits by."""
    n_h = centre.shape[0]
    total = 0.0
    phi = th0
    # per step: chord direction and its normal, chord length, sinc and its derivative
    grad_d = np.zeros(n_h)  # accumulates dD/d delta_m
    suffix = 0.0  # sum over i > m of L_i V_i . e_perp_i, built from the last step back
    ex = np.empty(n_h)
    ey = np.empty(n_h)
    ln = np.empty(n_h)
    sg = np.empty(n_h)
    dsg = np.empty(n_h)
    for i in range(n_h):
        s, dl = centre[i, 0], centre[i, 1]
        mid = phi + 0.5 * dl
        ex[i], ey[i] = math.cos(mid), math.sin(mid)
        u = 0.5 * dl
        sg[i] = sinc(u)
        dsg[i] = 0.0 if u == 0.0 else 0.5 * (u * math.cos(u) - math.sin(u)) / (u * u)
        ln[i] = s * dt * sg[i]
        phi += dl
    for i in range(n_h):
        vx, vy = vsum[i, 0], vsum[i, 1]
        along = vx * ex[i] + vy * ey[i]
        term = half[i, 0] * abs(along * dt * sg[i])
        total += term
        score[i, 0] += term
    for m in range(n_h - 1, -1, -1):
        vx, vy = vsum[m, 0], vsum[m, 1]
        along = vx * ex[m] + vy * ey[m]
        across = -vx * ey[m] + vy * ex[m]
        own = centre[m, 0] * dt * dsg[m] * along + 0.5 * ln[m] * across
        grad_d[m] = suffix + own
        suffix += ln[m] * across
        term = half[m, 1] * abs(grad_d[m])
        total += term
        score[m, 1] += term
    # second order: 1/2 sum_qq' M_qq' h_q h_q'
    quad = 0.0
    tail = 0.0  # sum over i > n of |V_i| Lhat_i
    for n in range(n_h - 1, -1, -1):
        vn = math.sqrt(vsum[n, 0] ** 2 + vsum[n, 1] ** 2)
        lhat = hi_speed[n] * dt
        term = 0.5 * (tail + _SAME * vn * lhat) * half[n, 1] ** 2
        quad += term
        score[n, 1] += term
        pair = tail + _MIXED * vn * lhat
        for m in range(n):  # pairs of heading changes m < n
            term = pair * half[n, 1] * half[m, 1]
            quad += term
            score[n, 1] += 0.5 * term
            score[m, 1] += 0.5 * term
        # speed of step n with heading changes m < n (|V_n| dt) and m = n (_MIXED |V_n| dt)
        for m in range(n + 1):
            term = half[n, 0] * vn * dt * half[m, 1] * (_MIXED if m == n else 1.0)
            quad += term
            score[n, 0] += 0.5 * term
            score[m, 1] += 0.5 * term
        tail += vn * lhat
    return total, quad


# ---------------------------------------------------------------------------------------------
# the bound of one box
# ---------------------------------------------------------------------------------------------


@inline
def reference_information(centre: NDArray[np.float64], xy0: NDArray[np.float64], th0: NDArray[np.float64],
                          dt: float, vis: NDArray[np.bool_], targets: NDArray[np.float64],
                          alt: NDArray[np.float64], rc: NDArray[np.float64], xy: NDArray[np.float64],
                          th: NDArray[np.float64], info: NDArray[np.float64]) -> None:
    r"""The reference information :math:`S^\circ` of the tangent plane: the centre plan's
    trajectory ``xy (U, H+1, 2)`` and, as if it saw every (a, k, j) that ``vis`` keeps,
    :math:`S^\circ_{jk} = \sum_{a: (a,k,j) \in V} R^{-1}_{ajk}` (the evaluator's R). Where the box
    decides line of sight this is the centre plan's own fused information."""
    n_u, n_h, n_j = vis.shape
    for a in range(n_u):
        rollout_row(xy0[a, 0], xy0[a, 1], th0[a], centre[a, :, 0], centre[a, :, 1], dt, xy[a], th[a])
    info[:] = 0.0
    for a in range(n_u):
        for k in range(n_h):
            px, py = xy[a, k + 1, 0], xy[a, k + 1, 1]
            for j in range(n_j):
                if not vis[a, k, j]:
                    continue
                add_information(info, k, j, targets[k, j, 0] - px, targets[k, j, 1] - py,
                                targets[k, j, 2] - alt[a], rc, a)


@inline
def tangent_reference(lo: NDArray[np.float64], hi: NDArray[np.float64], b: int, vis: NDArray[np.bool_],
                      targets: NDArray[np.float64], alt: NDArray[np.float64], xy0: NDArray[np.float64],
                      th0: NDArray[np.float64], dt: float, rc: NDArray[np.float64],
                      kalman: tuple[NDArray[np.float64], ...], full: bool,
                      scratch: tuple[NDArray[np.float64], ...]) -> float:
    r"""Point 1 for box b of ``lo, hi (N, U, H, 2)``: its centre and half-widths, the reference
    information (:func:`reference_information`) and its trajectory, the Kalman recursion at it
    and the weights :math:`W` (:func:`adjoint_weights`), into ``scratch``
    (:func:`tangent_scratch`); returns the reference objective :math:`F(S^\circ)`."""
    p0, phi, qd, gamma = kalman
    centre, half, xy, th, info, cov, det, w, _, p, tmp, adj, _ = scratch
    n_u, n_h = vis.shape[0], vis.shape[1]
    for a in range(n_u):
        for i in range(n_h):
            for q in range(2):
                centre[a, i, q] = 0.5 * (lo[b, a, i, q] + hi[b, a, i, q])
                half[a, i, q] = 0.5 * (hi[b, a, i, q] - lo[b, a, i, q])
    reference_information(centre, xy0, th0, dt, vis, targets, alt, rc, xy, th, info)
    propagate_one(p0, phi, qd, info, cov, p, tmp)
    f_ref = objective_one(cov, gamma, dt, full, det)
    adjoint_weights(phi, qd, cov, gamma, dt, full, w, adj)
    return f_ref


@inline
def tangent_bound(lo: NDArray[np.float64], hi: NDArray[np.float64], b: int, centres: NDArray[np.float64],
                  radii: NDArray[np.float64], vis: NDArray[np.bool_], xr: NDArray[np.float64],
                  mbar: NDArray[np.float64], targets: NDArray[np.float64], alt: NDArray[np.float64],
                  xy0: NDArray[np.float64], th0: NDArray[np.float64], dt: float, rc: NDArray[np.float64],
                  kalman: tuple[NDArray[np.float64], ...], full: bool,
                  scratch: tuple[NDArray[np.float64], ...], score: NDArray[np.float64]) -> float:
    r"""The tangent bound of box b of ``lo, hi (N, U, H, 2)`` (module docstring): ``centres (U, H,
    2)``, ``radii (U, H)`` its position discs, ``vis (U, H, J)`` the (a, k, j) it cannot rule out,
    with their squared ground-range intervals ``xr (U, H, J, 2)`` and dominating matrices ``mbar
    (U, H, J, 3)``; ``kalman = (p0, phi, qd, gamma)``; ``scratch`` from :func:`tangent_scratch`.
    :func:`tangent_reference` minus :func:`information_spread`; ``score (U, H, 2)`` receives each
    control's share of the spread."""
    f_ref = tangent_reference(lo, hi, b, vis, targets, alt, xy0, th0, dt, rc, kalman, full, scratch)
    return f_ref - information_spread(lo, hi, b, centres, radii, vis, xr, mbar, targets, alt, th0, dt, rc,
                                      scratch, score)


@inline
def information_spread(lo: NDArray[np.float64], hi: NDArray[np.float64], b: int,
                       centres: NDArray[np.float64], radii: NDArray[np.float64], vis: NDArray[np.bool_],
                       xr: NDArray[np.float64], mbar: NDArray[np.float64], targets: NDArray[np.float64],
                       alt: NDArray[np.float64], th0: NDArray[np.float64], dt: float,
                       rc: NDArray[np.float64], scratch: tuple[NDArray[np.float64], ...],
                       score: NDArray[np.float64]) -> float:
    r"""Points 2–4 for box b, after :func:`tangent_reference` filled ``scratch``: a bound on
    :math:`\max_u \sum_{(a,k,j) \in V} g_{jk}(t_{jk} - p_{ak}(u)) - \sum_{(a,k,j) \in V}
    g_{jk}(t_{jk} - p_{ak}(c))` over the box, per step of each UAV by the Taylor form or by the
    dominating matrices, whichever is closer; ``score (U, H, 2)`` receives each control's share."""
    centre, half, xy, _, _, _, _, w, vsum, _, _, _, chords = scratch
    n_u, n_h, n_j = vis.shape
    rest = 0.0
    score[:] = 0.0
    for a in range(n_u):
        for k in range(n_h):
            vsum[k, 0] = 0.0
            vsum[k, 1] = 0.0
        dev = 0.0  # a bound on |p_k(u) - p_k(c)|: the chords' deviations summed
        phi_w = 0.0
        for k in range(n_h):
            d_lo, d_hi = lo[b, a, k, 1], hi[b, a, k, 1]
            turn = phi_w + 0.5 * half[a, k, 1]  # |phi_k - phi_k(c)| <= sum_{m<k} h_m + h_k / 2
            abs_max = max(abs(d_lo), abs(d_hi))
            abs_min = 0.0 if (d_lo <= 0 and d_hi >= 0) else min(abs(d_lo), abs(d_hi))
            l_c = centre[a, k, 0] * dt * sinc(0.5 * centre[a, k, 1])
            chords[k] = l_c
            l_lo = lo[b, a, k, 0] * dt * sinc(0.5 * abs_max)
            l_hi = hi[b, a, k, 0] * dt * sinc(0.5 * abs_min)
            dev += max(l_hi - l_c, l_c - l_lo) + l_c * turn
            phi_w += half[a, k, 1]
            rho = min(dev, 2.0 * radii[a, k])
            px, py = xy[a, k + 1, 0], xy[a, k + 1, 1]
            h00_0 = h00_1 = h01_0 = h01_1 = h11_0 = h11_1 = 0.0
            g_c = 0.0
            cx, cy, r = centres[a, k, 0], centres[a, k, 1], radii[a, k]
            for j in range(n_j):
                if not vis[a, k, j]:
                    continue
                w00, w01, w11 = w[k, j, 0, 0], w[k, j, 0, 1], w[k, j, 1, 1]
                tx, ty = targets[k, j, 0], targets[k, j, 1]
                dz = targets[k, j, 2] - alt[a]
                g, gx, gy = weighted_information(tx - px, ty - py, dz, w00, w01, w11, rc, a)
                g_c += g
                vsum[k, 0] -= gx  # d = t - p: the gradient in p is minus the gradient in d
                vsum[k, 1] -= gy
                e00_0, e00_1, e01_0, e01_1, e11_0, e11_1 = hessian_entries(
                    tx - cx - r, tx - cx + r, ty - cy - r, ty - cy + r, xr[a, k, j, 0], xr[a, k, j, 1],
                    dz * dz, w00, w01, w11, rc, a)
                h00_0, h00_1 = h00_0 + e00_0, h00_1 + e00_1
                h01_0, h01_1 = h01_0 + e01_0, h01_1 + e01_1
                h11_0, h11_1 = h11_0 + e11_0, h11_1 + e11_1
            lam = max(largest_eigenvalue_bound(h00_0, h00_1, h01_0, h01_1, h11_0, h11_1), 0.0)
            # this step's terms by the Taylor form, or by the dominating matrices (G <= <W, Mbar>
            # for every position of the disc) where those are closer: the Taylor form costs at
            # most lam rho^2 / 2 plus its linear part, at most rho |v|
            taylor = 0.5 * lam * rho * rho
            flat = 0.0
            for j in range(n_j):
                if vis[a, k, j]:
                    flat += (w[k, j, 0, 0] * mbar[a, k, j, 0] + 2.0 * w[k, j, 0, 1] * mbar[a, k, j, 1]
                             + w[k, j, 1, 1] * mbar[a, k, j, 2])
            flat -= g_c
            v_norm = math.sqrt(vsum[k, 0] ** 2 + vsum[k, 1] ** 2)
            if flat < taylor + rho * v_norm:
                rest += max(flat, 0.0)
                vsum[k, 0] = 0.0
                vsum[k, 1] = 0.0
                c = flat / rho if rho > 0.0 else 0.0
            else:
                rest += taylor
                c = lam * rho
            # the step's share per control: c times how much the control widens rho
            if c > 0.0:
                along = 0.0  # sum of the centre's chord lengths after step m, up to step k
                for m in range(k, -1, -1):
                    score[a, m, 0] += c * half[a, m, 0] * dt
                    score[a, m, 1] += c * half[a, m, 1] * (along + 0.5 * chords[m])
                    along += chords[m]
        for k in range(n_h - 2, -1, -1):  # V_i = sum_{k >= i} v_k
            vsum[k, 0] += vsum[k + 1, 0]
            vsum[k, 1] += vsum[k + 1, 1]
        first, second = linear_part_bound(centre[a], half[a], hi[b, a, :, 0], th0[a], dt, vsum, score[a])
        rest += first + second
    return rest


@jit
def tangent_scratch(n_u: int, n_h: int, n_j: int) -> tuple[NDArray[np.float64], ...]:
    """The work arrays of :func:`tangent_bound`, allocated once per call of the box bound."""
    return (np.empty((n_u, n_h, 2)), np.empty((n_u, n_h, 2)), np.empty((n_u, n_h + 1, 2)),
            np.empty((n_u, n_h + 1)), np.empty((n_h, n_j, 2, 2)), np.empty((n_h, n_j, 4, 4)),
            np.empty((n_h, n_j)), np.empty((n_h, n_j, 2, 2)), np.empty((n_h, 2)), np.empty((4, 4)),
            np.empty((4, 4)), np.empty((5, 4, 4)), np.empty(n_h))
