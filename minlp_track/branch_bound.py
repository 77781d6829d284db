"""Moved: :mod:`minlp_track.exact.branch_bound`. This module keeps the old import path working."""

# Re-exports: every public name of the old module, from where it lives now.
