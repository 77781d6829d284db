"""Estimation (layer 4): the Kalman tracks, the decentralized fusion between UAVs, and the
tracking metrics."""
