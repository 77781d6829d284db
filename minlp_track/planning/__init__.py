"""Planners of one window (layer 6): the shared interface (:mod:`~minlp_track.planning.base`), the
paper's multi-start Nelder–Mead heuristic (:mod:`~minlp_track.planning.nelder_mead`) and the aimed
planner (:mod:`~minlp_track.planning.aimed`)."""
