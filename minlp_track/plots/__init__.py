"""Figures (layer 10): scenario maps, runs and experiments (:mod:`~minlp_track.plots.loop`), and the
census (:mod:`~minlp_track.plots.census`)."""
