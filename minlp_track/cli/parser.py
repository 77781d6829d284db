"""The ``minlp-track`` parser (:func:`build_parser`: one subcommand per module of this package)
and the dispatch (:func:`main`): a command's result is its exit status; a user error is one line
and status 2; a stop signal is ``interrupted`` and 128 + its number; a closed stdout stops quietly."""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence

from ..core.errors import ScenarioError, WindowFileError
from ..core.version import __version__
from . import census, compare, experiment, export, gap, methods, plot, scenario, simulate, window
from .console import CliError

#: The commands in the order ``--help`` lists them.
COMMANDS = (scenario, simulate, window, gap, export, methods, experiment, census, compare, plot)


def build_parser() -> argparse.ArgumentParser:
    """The command line: ``minlp-track COMMAND [options]``."""
    parser = argparse.ArgumentParser(
        prog="minlp-track",
        description="Decentralized UAV tracking among buildings and the exact MINLP behind it.",
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for command in COMMANDS:
        command.add_parser(sub)
    return parser


def _by_signal() -> str:
    """`` by SIGTERM`` when a signal other than Ctrl-C's stopped the command, else nothing."""
    import signal

    from ..core.signals import received, signal_name

    signum = received()
    return "" if signum in (None, signal.SIGINT) else f" by {signal_name(signum)}"


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``minlp-track`` with ``argv`` (default: the process's arguments); the exit status."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse printed its one-line error (or --help): return its code
        return int(exc.code or 0) if not isinstance(exc.code, str) else 2
    from ..core.signals import exit_status, stop_signals

    try:
        with stop_signals():  # SIGTERM and SIGHUP stop a command as Ctrl-C does
            status = int(args.func(args))
        return exit_status() if status == 130 else status  # 128 + the signal's number
    except (ScenarioError, CliError, WindowFileError) as exc:
        print(f"minlp-track: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"minlp-track: interrupted{_by_signal()}", file=sys.stderr)
        return exit_status()
    except BrokenPipeError:  # output piped into `head` and the like: stop quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
