"""Exact methods for one window (layer 7): formulations, solver drivers and certified bounds — one
layer above the planners and the model (:mod:`minlp_track.problem`), one below the registry that
names them (:mod:`minlp_track.methods`).

Its modules, lowest first (each imports only those above it in this list):

================================================  ======================================================
:mod:`~minlp_track.exact.results`                 :class:`MethodResult`, the gap formula, the re-check
:mod:`~minlp_track.exact.solvers.deadline`        hard time limits: solver calls in a child, killed when late
:mod:`~minlp_track.exact.solvers.options`         solver option files (``.set``, ``.opt``)
:mod:`~minlp_track.exact.solvers.pyomo_run`       build → warm start → solve → load → re-check, once for
                                                  every Pyomo-based driver
:mod:`~minlp_track.exact.shadows`                 the shadow test (where no plan can see a target)
:mod:`~minlp_track.exact.information_bound`       a cheap certified bound
:mod:`~minlp_track.exact.formulations`            the Pyomo transcription of (1)–(30), literal and tightened
:mod:`~minlp_track.exact.branch_bound`            certified branch and bound on the controls
:mod:`~minlp_track.exact.solvers.confirm`         a global solver's "infeasible" checked before it counts
:mod:`~minlp_track.exact.solvers.scip`            SCIP (global, certified dual bound); MAiNGO and Gurobi
                                                  (:mod:`~minlp_track.exact.solvers.maingo`,
                                                  :mod:`~minlp_track.exact.solvers.gurobi`) likewise
:mod:`~minlp_track.exact.solvers.casadi_local`    Ipopt and Bonmin through CasADi (local: never a bound)
:mod:`~minlp_track.exact.solvers.casadi_native`   the window as a native CasADi NLP (local)
:mod:`~minlp_track.exact.polish`                  the heuristic's plan polished by Ipopt
================================================  ======================================================

The package itself imports nothing: import each method from its module.
"""
