"""``minlp-track plot``: the figures of an experiment's results (the paper's Figs. 2-9), of a census, or
of a comparison (``minlp-track compare``: the paired differences)."""

from __future__ import annotations

import argparse
from pathlib import Path

from .console import CliError
from .options import Commands
from .outputs import input_file, make_output_dir, output_dir, writes_outputs


def add_parser(sub: Commands) -> None:
    p = sub.add_parser("plot", help="figures of an experiment's results (the paper's Figs. 2-9), "
                                    "of a census or of a comparison")
    p.add_argument("results", metavar="results.nc")
    p.add_argument("--out", required=True, metavar="DIR", help="directory for the figures")
    p.set_defaults(func=run)


@writes_outputs
def run(args: argparse.Namespace) -> int:
    from ..plots.loop import save_experiment_figures
    from ..studies.census import is_census_file, open_census
    from ..studies.compare import is_compare_file
    from ..studies.experiment import check_results_file, is_results_file

    src = input_file(args.results, "results")
    if is_compare_file(src):
        return _plot_compare(src, args)
    census = is_census_file(src)
    try:  # the whole file is checked (its layout) before any figure is drawn
        ds = open_census(src) if census else check_results_file(src)
    except ValueError as exc:
        raise CliError(str(exc) if census or is_results_file(src) else f"{exc} (nor a census file)") from None
    if not (ds["done"].values == 1).any():
        failed = int((ds["error"].values.astype(str) != "").sum())
        what = "window" if census else "run"
        raise CliError(f"{src}: no finished {what} yet ({failed} failed): nothing to plot (the "
                       f"{'census' if census else 'experiment'} command that wrote it resumes it)")
    out = make_output_dir(output_dir(args.out, "--out"), "--out")
    if census:
        from ..plots.census import save_census_figures

        paths = save_census_figures(src, out)
    else:
        paths = save_experiment_figures(src, out)
    for path in paths:
        print(f"wrote {path}")
    return 0


def _plot_compare(src: Path, args: argparse.Namespace) -> int:
    """The figure of a comparison file (``minlp-track compare``), its whole layout checked first."""
    from ..plots.compare import save_compare_figures
    from ..studies.compare import open_compare

    try:
        ds = open_compare(src)
    except ValueError as exc:
        raise CliError(str(exc)) from None
    if not (ds["done"].values == 1).any():
        failed = int((ds["error"].values.astype(str) != "").sum())
        raise CliError(f"{src}: no finished run yet ({failed} failed): nothing to plot (the compare "
                       "command that wrote it resumes it)")
    out = make_output_dir(output_dir(args.out, "--out"), "--out")
    for path in save_compare_figures(src, out):
        print(f"wrote {path}")
    return 0
