"""Transcriptions of a planning window into optimisation models (Pyomo, CasADi)."""
