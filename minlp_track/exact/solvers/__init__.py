"""The solver drivers of the exact layer: SCIP, MAiNGO, Gurobi, Ipopt and Bonmin (CasADi), their
option files, the hard deadline that runs them in a child process, and the check of a global
solver's "infeasible"."""
