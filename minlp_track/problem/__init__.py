"""The planning problem (layer 5): the window a UAV plans over (and its file format), and the
evaluator of a plan, the single definition of the objective and the constraints."""
