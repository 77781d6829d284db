"""``minlp-track export``: write a window as .nl and .gms with a table of best known bounds."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from .console import CliError
from .options import (
    Commands,
    add_methods,
    add_time_limit,
    add_window_selection,
    resolved_methods,
    window_from_args,
)
from .outputs import free_names, free_prefix, make_output_dir, output_dir, writes_outputs

if TYPE_CHECKING:
    from ..problem.window import Window


def add_parser(sub: Commands) -> None:
    p = sub.add_parser("export", help="write a window as .nl and .gms with a table of best known bounds")
    add_window_selection(p, "export")
    p.add_argument("--name", help="instance name (default: from the window)")
    p.add_argument("--out", default="exported",
                   help="directory, created if absent (default ./exported; the committed library is "
                        "models/instances, whose better known bounds are never replaced by worse ones)")
    add_methods(p, "certifiers to run besides the branch and bound (which always runs), comma separated, "
                   "each bound in the table's dual_NAME column: " + ", ".join(_optional_certifiers()))
    add_time_limit(p, "time of the branch and bound (and of SCIP and MAiNGO if asked for) for the "
                      "table's certified dual bounds, in s each (default 60)", default=60.0)
    p.add_argument("--scip", action="store_true",
                   help="also SCIP: its bound in the table's dual_scip (alias of --method scip)")
    p.add_argument("--maingo", action="store_true",
                   help="also MAiNGO (pip install 'minlp-track[maingo]'): its bound in dual_maingo (alias of "
                        "--method maingo)")
    p.set_defaults(func=run)


@writes_outputs
def run(args: argparse.Namespace) -> int:
    from ..core.errors import SolverMissingError
    from ..studies.export import export_window

    out = output_dir(args.out, "--out")
    _check_library(args, out)
    win = _exportable_window(args)  # checks --window before the folder is made
    scen = win.meta.get("scenario", "window")
    name = args.name or f"w_{scen}_u{win.n_uavs}_h{win.horizon_steps}_s{win.step}"
    free_prefix(out, f"{name}.", f"--out {args.out}")  # NAME.nl, NAME.sol, ...: before the solvers run
    make_output_dir(out, "--out")
    try:
        row = export_window(win, name, out, args.seed, args.time_limit, solvers=_certifiers(args))
    except (SolverMissingError, ValueError) as exc:
        raise CliError(str(exc)) from None
    except OSError as exc:  # the library's files are staged in a hidden folder: name the file, not it
        if isinstance(exc, BrokenPipeError):
            raise
        raise CliError(_export_error(out, exc)) from None
    _print_row(row, name, out)
    return 0


def _optional_certifiers() -> tuple[str, ...]:
    """The certifiers ``--method`` chooses among (:data:`minlp_track.studies.export.OPTIONAL_CERTIFIERS`,
    from the registry)."""
    from ..methods import registry

    return tuple(s.name for s in map(registry.get, registry.BACKENDS) if s.library_model
                 and s.name not in ("information", "bnb"))


def _certifiers(args: argparse.Namespace) -> tuple[str, ...]:
    """The certifiers asked for besides the branch and bound: ``--method`` and the alias flags."""
    chosen = [*(args.method or ()), *(c for c in ("scip", "maingo") if getattr(args, c))]
    return tuple(c for c in dict.fromkeys(chosen) if c != "bnb")


def _check_library(args: argparse.Namespace, out: Path) -> None:
    """Before any work: the library's table and bounds file are free to write and the table
    reads, the instance name is valid, every certifier asked for is one and is installed."""
    from ..core.errors import SolverMissingError
    from ..studies.export import SOLU, TABLE, check_instance_name, check_table

    free_names(out, (TABLE, SOLU), f"--out {args.out}")  # before check_table reads the table
    try:
        if args.name is not None:
            check_instance_name(args.name)
        if out.is_dir():
            check_table(out)
    except (SolverMissingError, ValueError) as exc:
        raise CliError(str(exc)) from None
    from ..studies.export import OPTIONAL_CERTIFIERS

    wrong = [c for c in _certifiers(args) if c not in OPTIONAL_CERTIFIERS]
    if wrong:
        raise CliError(f"--method {wrong[0]}: not a certifier of the library (its certifiers: bnb, always, "
                       f"and {', '.join(OPTIONAL_CERTIFIERS)})")
    resolved_methods(_certifiers(args))  # before the window is built


def _exportable_window(args: argparse.Namespace) -> Window:
    """The window, refused if the exact formulations cannot transcribe it."""
    if args.integration == "kalman-bucy":  # before the closed loop that builds the window
        raise CliError("--integration kalman-bucy: export writes the exact formulations, which transcribe "
                       "the discrete integration rule")
    win = window_from_args(args)
    from ..exact.formulations.pyomo_literal import unsupported_reason

    reason = unsupported_reason(win)
    if reason is not None:
        raise CliError(f"--window {args.window}: {reason}")
    return win


def _print_row(row: dict[str, str], name: str, out: Path) -> None:
    """The files written and the instance's row of the table."""
    from ..studies.export import CERTIFIERS, INSTANCE_FILES, SOLU, TABLE

    written = [out / f"{name}{suffix}" for suffix in INSTANCE_FILES if (out / f"{name}{suffix}").is_file()]
    print(f"wrote {', '.join(map(str, [*written, out / TABLE, out / SOLU]))}")
    print(f"{name}: {row['binaries']} binaries, {row['variables']} variables, {row['constraints']} "
          f"constraints; primal {row['primal'] or '-'}, certified dual {row['dual']} "
          f"(table: {out / 'bounds.csv'})")
    for c in CERTIFIERS:
        if row.get(f"dual_{c}"):
            print(f"  certified by {c}: {row[f'dual_{c}']}")


def _export_error(out: Path, exc: OSError) -> str:
    """The one line of a disk fault while the library was written: the folder, the file (by its
    name in the library, not in the hidden staging folder) and the reason."""
    what = f"cannot write {Path(exc.filename).name}" if exc.filename else "cannot write the library"
    return f"--out {out}: {what} ({exc.strerror or exc})"
