"""Constants shared by the compiled kernels and the models above them, kept in the lowest layer so
that the kernels need nothing of the layers that explain them."""

#: The floor :math:`\varepsilon` (m²) on the squared ground range :math:`\rho^2 = \Delta x^2 +
#: \Delta y^2` of the converted radar covariance, so that no model divides by 0 exactly overhead;
#: what it changes is derived in :func:`minlp_track.world.sensing.ground_covariance_entries`.
RHO2_FLOOR_M2 = 1e-9
