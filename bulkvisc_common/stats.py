"""Pooling independent estimates of one quantity.

:func:`inverse_variance_mean` is the one place where the project pools independent
measurements that each carry a standard error (equilibrium states of one φ, sampling groups
of one φ, the two time steps of a Green–Kubo campaign): the inverse-variance weighted mean,
its error √(1/Σw), widened by the Birge factor max(1, √(χ²/dof)) when the estimates scatter
about the mean by more than their errors say.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

__all__ = ["inverse_variance_mean"]


def inverse_variance_mean(values: Sequence[float],
                          errors: Sequence[float]) -> tuple[float, float, float | None]:
    """(mean, error, χ²/dof) of independent estimates with standard errors.

    Weights w = 1/σ²; mean Σwx/Σw; error √(1/Σw) × max(1, √(χ²/dof)) with
    χ² = Σw(x − mean)² and dof = n − 1; χ²/dof is ``None`` for one estimate (returned as it
    is). Raises ``ValueError`` for no estimates, mismatched lengths or an error that is not
    > 0."""
    x = np.asarray(values, float).ravel()
    e = np.asarray(errors, float).ravel()
    if x.size == 0 or x.shape != e.shape:
        raise ValueError(f"inverse_variance_mean needs as many errors as values (>= 1); got "
                         f"{x.size} values and {e.size} errors")
    if not np.all(e > 0):
        raise ValueError("inverse_variance_mean: every error must be > 0")
    w = 1.0 / e**2
    mean = float(np.sum(w * x) / np.sum(w))
    err = float(np.sqrt(1.0 / np.sum(w)))
    if x.size == 1:
        return mean, err, None
    chi2_dof = float(np.sum(w * (x - mean) ** 2)) / (x.size - 1)
    return mean, err * max(1.0, float(np.sqrt(chi2_dof))), chi2_dof
