r"""The importance function γ (31): a sum of circular Gaussians over the ground plane.

.. math:: \gamma(x) = \sum_{k=1}^{q} \frac{1}{\sqrt{(2\pi)^n|\Sigma|}}
          \exp\!\big(-c\,(x-\mu_k)\Sigma^{-1}(x-\mu_k)^\top\big),\qquad
          \Sigma = \sigma^2 I,\ n = 2,

with :math:`c = 1/2` for ``form = "pdf"`` (a Gaussian density, as the text says) and :math:`c = 1`
for ``form = "literal"`` ((31) exactly as printed).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .entities import Importance


def gamma(importance: Importance, xy: ArrayLike) -> NDArray[np.float64]:
    """γ at ground points ``(..., 2)`` (units 1/m²)."""
    p = np.asarray(xy, dtype=float)
    mu = np.asarray(importance.means_m, dtype=float)
    s2 = importance.sigma_m**2
    c = 0.5 if importance.form == "pdf" else 1.0
    d2 = np.sum((p[..., None, :] - mu) ** 2, axis=-1)
    return np.sum(np.exp(-c * d2 / s2), axis=-1) / (2 * np.pi * s2)
