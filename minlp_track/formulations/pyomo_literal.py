"""Moved: :mod:`minlp_track.exact.formulations.pyomo_literal`. This module keeps the old import path
working."""

# Re-exports: every public name of the old module, from where it lives now.
from minlp_track.exact.formulations.pyomo_literal import (  # noqa: F401
    EPS_SIDE,
    SINC_COEFFS,
    FormulationOptions,
    assign_solution,
    build_model,
    max_violation,
    sinc_poly,
    tighten,
)
