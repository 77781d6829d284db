"""Transcriptions of a planning window into optimisation models: the Pyomo MINLP (1)–(30),
literal and tightened (:mod:`~minlp_track.exact.formulations.pyomo_literal`). CasADi reaches the
same model through its ``.nl`` file (:mod:`minlp_track.exact.solvers.casadi_local`)."""
