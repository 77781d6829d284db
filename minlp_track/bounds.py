"""Moved: :mod:`minlp_track.exact.information_bound` (the bound) and :mod:`minlp_track.exact.shadows`
(the shadow test). This module keeps the old import path working."""

# Re-exports: every public name of the old module, from where it lives now.
