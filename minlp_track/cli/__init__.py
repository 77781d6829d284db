"""The ``minlp-track`` command line.

One module per command (``scenario``, ``simulate``, ``window``, ``gap``, ``export``,
``experiment``, ``census``, ``plot``), each with its ``add_parser`` and ``run``;
:mod:`~minlp_track.cli.parser` builds the parser from them and dispatches;
:mod:`~minlp_track.cli.options` declares the options several commands share, once;
:mod:`~minlp_track.cli.values` the options' value types; :mod:`~minlp_track.cli.outputs` the rules
every output and input follows; :mod:`~minlp_track.cli.console` the one-line error and progress.
Pyomo, CasADi, Dask and the solvers are imported only inside the commands that run them.
"""

from .parser import build_parser, main

__all__ = ["build_parser", "main"]
