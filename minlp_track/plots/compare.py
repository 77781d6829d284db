"""The figure of a comparison (:mod:`minlp_track.studies.compare`): the paired differences.

One panel per metric (:data:`~minlp_track.studies.paired.METRICS`), the UAV counts along the
horizontal axis; per planner but the first, the paired difference of every run (small dots) and
their mean with its 95 % bootstrap interval (a marker with an error bar: the numbers of the table
``minlp-track compare`` prints, :func:`~minlp_track.studies.compare.paired_summary`). Below the
zero line a planner is better than the first.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ..studies.compare import file_spec, open_compare, paired_summary
from ..studies.paired import METRICS
from .loop import _agg, _save

#: The figure's file name.
COMPARE_FIGURE = "compare_differences.png"
#: Each metric's axis label and the factor to the unit shown.
_AXES = {"final_metric_m4": ("paper's metric at the end (m⁴)", 1.0),
         "lost_fraction": ("lost tracks at the end (% of targets)", 100.0),
         "mean_log10_metric": ("mean log10 metric over the run", 1.0),
         "plan_time_s": ("time per plan (ms)", 1e3)}


def _figure(ds: Any) -> Any:
    plt = _agg()
    spec = file_spec(ds)
    summary = paired_summary(ds)
    others = list(enumerate(spec.planners))[1:]
    done = ds["done"].values.astype(bool)
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    x = np.arange(len(spec.uav_counts))
    width = 0.6 / max(len(others), 1)
    for ax, metric in zip(axes.ravel(), METRICS, strict=True):
        label, scale = _AXES[metric]
        m = METRICS.index(metric)
        ax.axhline(0.0, color="0.4", lw=0.8)
        for k, (p, name) in enumerate(others):
            shift = (k - (len(others) - 1) / 2) * width
            colour = f"C{k}"
            for c, n in enumerate(spec.uav_counts):
                both = done[0, c] & done[p, c]
                v = ds[metric].values[:, c]
                d = (v[p] - v[0])[both] * scale
                d = d[np.isfinite(d)]
                ax.scatter(np.full(len(d), x[c] + shift), d, s=8, color=colour, alpha=0.35, lw=0)
                diff = summary[n][p].differences[m]
                if np.isfinite(diff.mean_difference):
                    mid = diff.mean_difference
                    err = [[(mid - diff.low) * scale], [(diff.high - mid) * scale]]
                    ax.errorbar(x[c] + shift, mid * scale, yerr=err, fmt="o", color=colour, capsize=4,
                                label=f"{name} − {spec.planners[0]}" if c == 0 else None)
        ax.set_xticks(x, [str(n) for n in spec.uav_counts])
        ax.set_xlabel("UAVs")
        ax.set_title(label, fontsize=10)
        ax.set_ylabel(f"planner − {spec.planners[0]}")
        ax.grid(alpha=0.3)
    axes.ravel()[0].legend(fontsize=8)
    fig.suptitle(f"Paired differences against {spec.planners[0]} (per run: dots; mean and 95 % bootstrap "
                 f"interval: bars; below 0 = better)", fontsize=10)
    return fig


def save_compare_figures(path: str | Path, out_dir: str | Path) -> list[Path]:
    """Draw the comparison file ``path``'s figure into ``out_dir``; the files written."""
    ds = open_compare(path)
    fig = _figure(ds)
    try:
        return [_save(fig, Path(out_dir) / COMPARE_FIGURE)]
    finally:
        _agg().close(fig)
