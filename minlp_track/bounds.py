"""Moved: :mod:`minlp_track.exact.information_bound` (the bound) and :mod:`minlp_track.exact.shadows`
(the shadow test). This module keeps the old import path working."""

# Re-exports: every public name of the old module, from where it lives now.
from minlp_track.exact.information_bound import (  # noqa: F401
    BoundResult,
    information_bound,
    lower_covariances,
    min_eigenvalue_bound,
    min_ground_range2,
)
from minlp_track.exact.shadows import (  # noqa: F401
    Shadow,
    ShadowSet,
    reachable_discs,
    shadow_of,
    sight_possible,
    window_shadows,
)
