"""Moved: :mod:`minlp_track.exact.formulations`. This package keeps the old import paths working."""
