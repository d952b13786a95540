"""AR(2) least squares on every n-th equation of the recursion (the report's printed matrix).

The report's §2.2.1 prints its regression matrix with rows ``[theta(0),
theta(1)]``, ``[theta(2), theta(3)]``, ...: every other equation of
``theta(k+2) = c1 theta(k+1) + c2 theta(k)``. Fitting on that subset shows
whether skipping rows could change the printed coefficients.
"""

from __future__ import annotations

import numpy as np

__all__ = ["ar2_least_squares_every"]


def ar2_least_squares_every(theta: np.ndarray, every: int = 2) -> np.ndarray:
    """Least squares for ``[c1, c2]`` on the equations ``k = 0, every, 2 every, ...`` only.

    Parameters
    ----------
    theta : array_like
        Uniformly sampled free response (rad).
    every : int, default 2
        Keep one equation in ``every``; 1 gives
        :func:`~pendulab.identification.ar2_least_squares`.

    Returns
    -------
    numpy.ndarray
        ``[c1, c2]`` (dimensionless).

    Raises
    ------
    ValueError
        If ``every`` is not a whole number >= 1, there are fewer than two
        equations left, or ``theta`` is not finite.
    """
    y = np.asarray(theta, dtype=float)
    if int(every) != every or every < 1:
        raise ValueError(f"every must be a whole number >= 1, got {every}")
    if not np.all(np.isfinite(y)):
        raise ValueError("theta has NaN or infinite samples")
    X = np.column_stack([y[1:-1], y[:-2]])[::every]
    if len(X) < 2:
        raise ValueError(f"{len(y)} samples leave {len(X)} equations; need at least 2")
    coefficients, *_ = np.linalg.lstsq(X, y[2:][::every], rcond=None)
    return coefficients
