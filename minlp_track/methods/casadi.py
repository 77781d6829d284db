"""The local solves through CasADi as methods: Ipopt on the continuous relaxation (``ipopt``) and
Bonmin's B-BB on the MINLP (``bonmin``), :mod:`minlp_track.exact.solvers.casadi_local`. Local
methods on a nonconvex problem: their values are reported as values, never as bounds; a report
gives each at most :data:`LOCAL_TIME_CAP_S`."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from .registry import Capability, MethodSpec, Request

if TYPE_CHECKING:
    from ..exact.results import MethodResult
    from ..problem.window import Window

#: The longest a report lets a local solve run (s).
LOCAL_TIME_CAP_S = 30.0


def _formulation_reason(window: Window) -> str | None:
    from ..exact.formulations.pyomo_literal import unsupported_reason

    return unsupported_reason(window)


def _runner(method: str, short: str) -> Any:
    def run(window: Window, request: Request) -> MethodResult:
        from ..exact.solvers.casadi_local import solve_casadi

        return solve_casadi(window, method, request.time_limit_s, heartbeat=request.heartbeat(method))

    return run


def _spec(name: str, label: str, short: str, summary: str) -> MethodSpec:
    return MethodSpec(
        name=name, label=label, short=short, capabilities=Capability.PLAN | Capability.LOCAL_VALUE
        | Capability.TIME_LIMIT, run=_runner(name, short), solver="CasADi", summary=summary,
        requires=("pyomo", "casadi"), distributions=("casadi", "Pyomo"),
        install_hint="install it with `pip install casadi pyomo`", skip_reason=_formulation_reason,
        time_cap_s=LOCAL_TIME_CAP_S, in_process=False, announce=f"{name} through CasADi (local)")


#: The labels are :data:`minlp_track.exact.solvers.casadi_local.CASADI_LABELS` (a test holds them
#: equal; written out so that listing the methods loads no solver code).
IPOPT = _spec("ipopt", "Ipopt (continuous relaxation, local)", "Ipopt",
              "Ipopt on the continuous relaxation through CasADi (a local value and its plan, never a bound)")
BONMIN = _spec("bonmin", "Bonmin B-BB (local on this nonconvex MINLP)", "Bonmin",
               "Bonmin's B-BB on the MINLP through CasADi (a local incumbent, never a bound)")

SPECS = (IPOPT, BONMIN)
