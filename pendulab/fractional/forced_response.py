"""Exact response to a zero-order-hold input by superposition of step responses.

A piecewise-constant input that holds ``U_k`` on [t_k, t_{k+1}) is a sum of
delayed steps, u(t) = Σ_k ΔU_k 1(t - t_k) with ΔU_k = U_k - U_{k-1} and
U_{-1} = 0. With zero initial conditions, a linear time-invariant system
(integer or fractional order) answers with

    y(t_n) = Σ_{k=0}^{n} ΔU_k s(t_n - t_k) = Σ_{k=0}^{n} ΔU_k s_{n-k},

where s is its step response sampled on the same uniform grid. This is a
discrete linear convolution of the increments with the sampled step
response: it is exact at the samples for a ZOH input (the only error is
that of ``s`` and of floating-point summation). It is computed with
:func:`scipy.signal.fftconvolve` (full, zero-padded, linear convolution:
O(N log N)) or, on request, by direct convolution (O(N²)).

Example, with a Bode plot of the same system in the shared style::

    import numpy as np
    from pendulab.fractional import FractionalTF
    from pendulab.plotting import plot_bode

    G = FractionalTF.parse("1/(s^0.5 + 1)")
    w = np.logspace(-2, 2, 200)
    plot_bode(w, {"1/(s^0.5+1)": G.frequency_response(w).complex})
    T = np.linspace(0, 10, 1001)
    y = G.forced_response(T, np.sign(np.sin(T))).outputs  # held square wave
"""

from __future__ import annotations

import numpy as np
from scipy.signal import fftconvolve

__all__ = ["zoh_forced_response"]


def zoh_forced_response(step, U, method: str = "fft") -> np.ndarray:
    """Response at the samples to a zero-order-hold input, from the sampled step response.

    y_n = Σ_{k=0}^{n} (U_k - U_{k-1}) s_{n-k}, with U_{-1} = 0: exact at the
    samples when the input holds ``U_k`` on [t_k, t_{k+1}) and ``step`` is
    the exact step response on the same uniform grid t_n = n h.

    Parameters
    ----------
    step : array_like
        Step response s(t_n) of the system at t_n = n h, n = 0 … N-1, in
        output units per input unit.
    U : array_like
        Input samples U_n (length N), held constant until the next sample.
    method : {"fft", "direct"}, optional
        ``"fft"`` (default): zero-padded :func:`scipy.signal.fftconvolve`,
        O(N log N), with rounding error of order 1e-16 × Σ|ΔU|·max|s|
        (prefer ``"direct"`` when s grows by many orders of magnitude, as for
        strongly unstable systems). ``"direct"``: :func:`numpy.convolve`,
        O(N²).

    Returns
    -------
    numpy.ndarray
        Output y(t_n), of length N.
    """
    s = np.asarray(step, dtype=float)
    u = np.asarray(U, dtype=float)
    if s.ndim != 1 or s.size < 1:
        raise ValueError("zoh_forced_response: step must be a non-empty 1-D array")
    if u.shape != s.shape:
        raise ValueError(f"zoh_forced_response: U has shape {u.shape}, expected {s.shape}")
    if not np.all(np.isfinite(u)):
        raise ValueError("zoh_forced_response: U must be finite")
    if not np.all(np.isfinite(s)):
        raise ValueError("zoh_forced_response: step response is not finite")
    if method not in ("fft", "direct"):
        raise ValueError(f"zoh_forced_response: method must be 'fft' or 'direct', got {method!r}")
    increments = np.diff(u, prepend=0.0)
    if method == "direct":
        return np.convolve(increments, s)[: s.size]
    return fftconvolve(increments, s, mode="full")[: s.size]
