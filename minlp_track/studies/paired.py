r"""Paired differences between planners flown on the same runs, with bootstrap intervals.

A comparison (:mod:`minlp_track.studies.compare`) flies every run (UAV count, run seed) once per
planner. Per run it keeps four numbers, each one "lower is better":

``final_metric_m4``
    the paper's metric at the end: the mean over the targets of ``min_det`` (the paper's metric
    per target, :func:`~minlp_track.studies.experiment.paper_metric`) at the last step, over the
    targets some UAV has detected by then (NaN if none has: the run has no value);
``lost_fraction``
    lost tracks at the end: the fraction of *all* the scenario's targets whose ``min_det`` at the
    last step equals ``large_det_m4`` (detected, then dropped by every UAV that held it) or is NaN
    (never detected); 0 when every target is held, 1 when none is;
``mean_log10_metric``
    the mean of :math:`\log_{10}` ``min_det`` over the targets and the steps 1…K where it is
    defined (not NaN), a lost track counting :math:`\log_{10}` ``large_det_m4``;
``plan_time_s``
    time per plan: the median over the run's plans (every step and UAV) of the planner's wall
    time (:attr:`~minlp_track.loop.simulation.RunResult.plan_wall_s`).

Paired difference
-----------------
For planner :math:`p` against the first planner :math:`0`, per run :math:`r` done by both,
:math:`d_r = x_{p,r} - x_{0,r}`. **Negative is better than the first planner** (every metric is
lower-is-better). A run where either value is NaN is left out of that metric's pairs.

Interval
--------
The 95 % percentile bootstrap interval of the mean paired difference
:math:`\bar d = \frac1n\sum_r d_r`: :math:`B` resamples (default 10,000) of the :math:`n` pairs
drawn with replacement (indices from an explicit :class:`numpy.random.Generator`), the mean of
each, and the 2.5th and 97.5th percentiles of those :math:`B` means (:func:`numpy.percentile`,
linear interpolation). The paired bootstrap resamples whole runs, so it keeps what pairing buys
(the run-to-run spread that both planners share cancels in :math:`d_r`) and assumes nothing about
the shape of :math:`d_r`'s distribution, which here is far from normal: the paper's metric at the
end jumps by :math:`\texttt{large\_det}/J` when one track is lost, so :math:`d_r` takes a few
discrete values. Its coverage is close to 95 % from about 20 pairs on and somewhat below it for
few pairs (the percentile interval is too narrow by about a factor :math:`\sqrt{(n-1)/n}`).
Identical planners give :math:`d_r = 0` for every run and an interval of zero width. An end of
the interval within :data:`ZERO_RTOL` times the largest :math:`|d_r|` of zero is zero: it is zero
up to rounding (a resample whose differences sum to zero), and an interval ending there does not
exclude zero.

Beside it, the counts of runs better (:math:`d_r < 0`), worse (:math:`d_r > 0`) and tied: a
distribution-free sanity check of the interval's direction (no Wilcoxon test is made of it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

#: Resamples of the bootstrap when none are given.
RESAMPLES = 10_000
#: The interval's coverage.
LEVEL = 0.95
#: The per-run metrics, in the order tables and figures show them.
METRICS = ("final_metric_m4", "lost_fraction", "mean_log10_metric", "plan_time_s")
#: Each metric in words (with its unit).
METRIC_LABELS = {
    "final_metric_m4": "paper's metric at the end (m^4)",
    "lost_fraction": "lost tracks at the end",
    "mean_log10_metric": "mean log10 metric over the run",
    "plan_time_s": "time per plan (s)",
}
#: An end of the interval within this fraction of the largest difference of 0 is 0 (rounding).
ZERO_RTOL = 1e-12
#: Most resampled means kept in memory at once (the resampling runs in chunks of this many).
CHUNK_VALUES = 4_000_000


@dataclass(frozen=True)
class PairedDifference:
    """One metric of one planner against the first planner over the runs both finished.

    Attributes
    ----------
    metric : str
        One of :data:`METRICS`.
    pairs : int
        Runs with a value for both planners (:math:`n`).
    mean_first, mean_other : float
        The metric's mean over those runs, for the first planner and for this one.
    mean_difference : float
        :math:`\\bar d`, the mean of ``other - first`` (negative: better than the first planner).
    low, high : float
        The percentile bootstrap interval of :math:`\\bar d` (NaN without pairs).
    better, worse, ties : int
        Runs with :math:`d_r < 0`, :math:`d_r > 0` and :math:`d_r = 0`.
    """

    metric: str
    pairs: int
    mean_first: float
    mean_other: float
    mean_difference: float
    low: float
    high: float
    better: int
    worse: int
    ties: int

    @property
    def excludes_zero(self) -> bool:
        """Whether the interval lies wholly on one side of zero."""
        return bool(self.low > 0 or self.high < 0)


def bootstrap_mean_interval(d: NDArray[np.float64], rng: np.random.Generator, resamples: int = RESAMPLES,
                            level: float = LEVEL) -> tuple[float, float]:
    """The percentile bootstrap interval of the mean of ``d`` (module docstring): ``resamples``
    resamples of ``len(d)`` values drawn with replacement by ``rng``; ``(nan, nan)`` for no values."""
    x = np.asarray(d, dtype=float)
    if x.ndim != 1 or not np.isfinite(x).all():
        raise ValueError(f"d: need a 1-d array of finite numbers, got shape {x.shape}")
    if resamples < 1:
        raise ValueError(f"resamples = {resamples!r}: must be >= 1")
    if not 0 < level < 1:
        raise ValueError(f"level = {level!r}: must be in (0, 1)")
    n = len(x)
    if n == 0:
        return (float("nan"), float("nan"))
    means = np.empty(resamples)
    step = max(1, CHUNK_VALUES // n)
    for lo in range(0, resamples, step):
        hi = min(resamples, lo + step)
        means[lo:hi] = x[rng.integers(0, n, size=(hi - lo, n))].mean(axis=1)
    tail = 100 * (1 - level) / 2
    low, high = np.percentile(means, [tail, 100 - tail])
    return (float(low), float(high))


def paired_difference(metric: str, first: NDArray[np.float64], other: NDArray[np.float64],
                      rng: np.random.Generator, resamples: int = RESAMPLES,
                      level: float = LEVEL) -> PairedDifference:
    """``other - first`` per run (the same runs, in the same order; NaN: no value), its mean and
    its bootstrap interval (:func:`bootstrap_mean_interval`), and the runs better and worse."""
    a, b = np.asarray(first, dtype=float), np.asarray(other, dtype=float)
    if a.shape != b.shape or a.ndim != 1:
        raise ValueError(f"first and other: need two 1-d arrays of one shape, got {a.shape} and {b.shape}")
    both = np.isfinite(a) & np.isfinite(b)
    d = b[both] - a[both]
    low, high = (_snap(v, d) for v in bootstrap_mean_interval(d, rng, resamples, level))
    return PairedDifference(metric, int(both.sum()), _mean(a[both]), _mean(b[both]), _mean(d), low, high,
                            int((d < 0).sum()), int((d > 0).sum()), int((d == 0).sum()))


def _snap(v: float, d: NDArray[np.float64]) -> float:
    """An end of the interval, 0 where it is 0 up to rounding: a mean of resampled differences
    that sum to zero is ±1e-17 (lost tracks move in steps of 1/J), and whether the interval
    excludes zero must not turn on its sign."""
    scale = float(np.abs(d).max()) if len(d) else 0.0
    return 0.0 if abs(v) <= ZERO_RTOL * scale else v


def _mean(v: NDArray[np.float64]) -> float:
    return float(v.mean()) if len(v) else float("nan")


def run_summaries(min_det: NDArray[np.float64], plan_wall_s: NDArray[np.float64],
                  large_det_m4: float) -> dict[str, NDArray[np.float64]]:
    """The four per-run metrics of the module docstring, each ``(...)``, from ``min_det``
    ``(..., J, K+1)`` and the plans' wall times ``plan_wall_s`` ``(..., K, U)`` (NaN: a slot
    without a plan, e.g. a UAV the run does not have)."""
    m = np.asarray(min_det, dtype=float)
    end = m[..., -1]
    with np.errstate(invalid="ignore", divide="ignore"):
        held = np.isfinite(end)
        count = held.sum(axis=-1)
        final = np.where(count > 0, np.where(held, end, 0.0).sum(axis=-1) / np.maximum(count, 1), np.nan)
        lost = (~held | (end == large_det_m4)).mean(axis=-1)
        logs = np.log10(m[..., 1:])
        ok = np.isfinite(logs)
        n_ok = ok.sum(axis=(-2, -1))
        total = np.where(ok, logs, 0.0).sum(axis=(-2, -1))
        mean_log = np.where(n_ok > 0, total / np.maximum(n_ok, 1), np.nan)
    w = np.asarray(plan_wall_s, dtype=float)
    plan = _nanmedian_rows(w.reshape(*w.shape[:-2], -1))
    return {"final_metric_m4": final, "lost_fraction": lost, "mean_log10_metric": mean_log,
            "plan_time_s": plan}


def _nanmedian_rows(flat: NDArray[np.float64]) -> NDArray[np.float64]:
    """The median of each row's finite values (NaN for a row without any), quietly."""
    out = np.full(flat.shape[:-1], np.nan)
    for idx in np.ndindex(*flat.shape[:-1]):
        row = flat[idx]
        row = row[np.isfinite(row)]
        if len(row):
            out[idx] = float(np.median(row))
    return out
