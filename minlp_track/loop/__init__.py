"""The closed loop (layer 8): the decentralized simulation, its Dask distribution, and the planners
by name."""
