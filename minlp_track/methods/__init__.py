"""The methods (layer 8, between :mod:`minlp_track.exact` and :mod:`minlp_track.loop`): one registry
of every method that plans or bounds a window, and one contract to run any of them.

================================================  ======================================================
:mod:`~minlp_track.methods.registry`              :class:`~minlp_track.methods.registry.MethodSpec`,
                                                  capabilities, availability, the contract,
                                                  :func:`~minlp_track.methods.registry.register`
:mod:`~minlp_track.methods.heuristics`            ``heuristic``, ``aimed``
:mod:`~minlp_track.methods.bounds`                ``information``, ``bnb``
:mod:`~minlp_track.methods.polish`                ``polish``
:mod:`~minlp_track.methods.global_solvers`        ``scip``, ``maingo``, ``gurobi``
:mod:`~minlp_track.methods.casadi`                ``ipopt``, ``bonmin``
:mod:`~minlp_track.methods.exact_planner`         :class:`~minlp_track.methods.exact_planner.ExactPlanner`:
                                                  an exact method in the closed loop
================================================  ======================================================

Importing a method's module loads no solver: each imports its driver in :mod:`minlp_track.exact`
when it runs.
"""

from .registry import (
    Availability,
    AvailabilityState,
    Capability,
    MethodSpec,
    PlannerOptions,
    Request,
    get,
    names,
    register,
    resolve,
    specs,
    unregister,
)

__all__ = ["Availability", "AvailabilityState", "Capability", "MethodSpec", "PlannerOptions", "Request",
           "get", "names", "register", "resolve", "specs", "unregister"]
