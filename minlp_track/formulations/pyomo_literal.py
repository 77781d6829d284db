"""Moved: :mod:`minlp_track.exact.formulations.pyomo_literal`. This module keeps the old import path
working."""

# Re-exports: every public name of the old module, from where it lives now.
