"""Studies (layer 9): the optimality gap of one window, the instance library export, the census of
windows and the Monte Carlo experiment, and the result files they write."""
