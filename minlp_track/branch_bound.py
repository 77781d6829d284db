"""Moved: :mod:`minlp_track.exact.branch_bound`. This module keeps the old import path working."""

# Re-exports: every public name of the old module, from where it lives now.
from minlp_track.exact.branch_bound import (  # noqa: F401
    INFO_CAP,
    MU_GRID,
    BoxContext,
    BranchBoundTrace,
    PseudoCosts,
    box_lower_bounds,
    branch_and_bound,
    dominating_information,
    position_discs,
)
