"""The free pendulum with viscous, quadratic and dry friction, and its sensitivities, by RK4.

:func:`swing_trajectory` integrates

    theta'' = -omega_n^2 sin(theta - theta_0) - 2 zeta omega_n theta'
              - c |theta'| theta' - mu sgn(theta')

from rest at ``theta_ref`` at time ``t_ref`` (an extremum), forward and
backward, with a fixed-step RK4 in plain floats (the step a fraction of the
period), and returns the angle, the rate and their sensitivities to the seven
parameters ``(omega_n, zeta, c, mu, theta_0, theta_ref, t_ref)``.

* **Reversals are exact.** Between reversals the dry friction's sign is
  constant and the equation smooth; a step over which the rate changes sign
  is cut where it vanishes (Illinois regula falsi on the RK4 step), and
  there the sign flips, or, going forward, the swing sticks for good if
  ``omega_n^2 |sin(theta - theta_0)| <= mu``. No smoothed sign, so no creep
  where a real pendulum stops.
* **Sensitivities are exact for the discrete model.** RK4 applied to the
  variational equations ``S' = A S + B`` with ``A``, ``B`` at the trajectory's
  own stages is the derivative of the RK4 step; each step's affine map of
  ``S`` is built vectorized over the steps with numpy, each reversal adds its
  saltation (the rate's sensitivity times ``f_after / f_before``), and the
  maps are composed by a log-depth parallel scan.

Why not :func:`scipy.integrate.solve_ivp` or :func:`scipy.integrate.odeint`:
on the 16 variational states one evaluation of a 5 s swing at 150 degrees
takes 64 ms (DOP853) and 30 ms (LSODA), their Python right-hand side being
called thousands of times, against 3.6 ms here (``benchmarks/free_swing.py``,
minimum of repeated runs), and neither stops at a reversal with the
sensitivities' jump. Against ``solve_ivp`` (DOP853,
``rtol = 1e-10``) at 64 steps per period the angle agrees within 2e-5 rad
over 5 s up to 150 degrees, and the sensitivities agree with central
differences to 1e-5 (``tests/identification/test_free_swing.py``).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["PARAMETERS", "swing_trajectory"]

#: Names of the parameter vector of :func:`swing_trajectory`, in order.
PARAMETERS = (
    "natural_frequency",
    "damping_ratio",
    "quadratic_drag",
    "coulomb_friction",
    "offset",
    "reference_angle",
    "reference_time",
)


def _rk4(state, h, s, constants):
    """One RK4 step of the swing, the dry friction's sign fixed at ``s``; also the stages."""
    w2, b, c, mu, th0 = constants
    sin = math.sin
    th, w = state
    a1 = -w2 * sin(th - th0) - b * w - c * abs(w) * w - mu * s
    th2, w_2 = th + 0.5 * h * w, w + 0.5 * h * a1
    a2 = -w2 * sin(th2 - th0) - b * w_2 - c * abs(w_2) * w_2 - mu * s
    th3, w_3 = th + 0.5 * h * w_2, w + 0.5 * h * a2
    a3 = -w2 * sin(th3 - th0) - b * w_3 - c * abs(w_3) * w_3 - mu * s
    th4, w_4 = th + h * w_3, w + h * a3
    a4 = -w2 * sin(th4 - th0) - b * w_4 - c * abs(w_4) * w_4 - mu * s
    return (
        th + h / 6.0 * (w + 2.0 * w_2 + 2.0 * w_3 + w_4),
        w + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4),
        (th, th2, th3, th4, w, w_2, w_3, w_4),
    )


def _reversal(state, h, s, constants, rate_end):
    """Step ``tau`` in ``(0, h)`` at which the rate vanishes (Illinois regula falsi on RK4)."""
    lo, hi, f_lo, f_hi, kept = 0.0, h, state[1], rate_end, 0
    tolerance = 1e-13 * (1.0 + constants[0])
    for _ in range(60):
        tau = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        th, w, stages = _rk4(state, tau, s, constants)
        if abs(w) < tolerance:
            break
        if s * w > 0:
            lo, f_lo = tau, w
            f_hi, kept = (0.5 * f_hi if kept == 1 else f_hi), 1
        else:
            hi, f_hi = tau, w
            f_lo, kept = (0.5 * f_lo if kept == -1 else f_lo), -1
    return tau, th, stages


def _march(p, times, h_max, forward):
    """Integrate from the reference extremum to ``times`` (away from it); RK4 with exact reversals.

    Returns the angles and rates at ``times`` and the events to replay for the
    sensitivities: the steps (sizes, stages, friction signs) and the marks
    ``("out", steps, i)``, ``("flip", steps, (f_before, f_after))`` and
    ``("stick", steps, None)``.
    """
    wn, zeta, c, mu, th0, th_ref, t_ref = (float(v) for v in p)
    constants = (wn * wn, 2.0 * zeta * wn, c, mu, th0)
    w2 = constants[0]
    direction = 1.0 if forward else -1.0
    # Before the extremum the swing moved towards it; after it, it moves back.
    away = math.copysign(1.0, th_ref - th0)
    s = -away if forward else away
    stuck = forward and w2 * abs(math.sin(th_ref - th0)) <= mu
    steps, stages, signs, marks = [], [], [], []
    t, state = t_ref, (th_ref, 0.0)
    angles, rates = np.empty(len(times)), np.empty(len(times))
    for i, target in enumerate(times):
        while not stuck and (target - t) * direction > 1e-9 * h_max:
            # Equal steps of at most h_max to the next output time.
            h = (target - t) / math.ceil(abs(target - t) / h_max * (1.0 - 1e-9))
            th1, w1, stage = _rk4(state, h, s, constants)
            if s * w1 >= 0.0:
                steps.append(h), stages.append(stage), signs.append(s)
                t, state = t + h, (th1, w1)
                continue
            tau, th_e, stage = _reversal(state, h, s, constants, w1)
            steps.append(tau), stages.append(stage), signs.append(s)
            t, state = t + tau, (th_e, 0.0)
            gravity = -w2 * math.sin(th_e - th0)
            if forward and abs(gravity) <= mu:
                stuck = True
                marks.append(("stick", len(steps), None))
                break
            marks.append(("flip", len(steps), (gravity - mu * s, gravity + mu * s)))
            s = -s
        angles[i], rates[i] = state
        marks.append(("out", len(steps), i))
    return angles, rates, (np.array(steps), np.array(stages), np.array(signs), marks)


def _step_maps(p, steps, stages, signs):
    """``Phi`` (m, 2, 2) and ``Psi`` (m, 2, 7): each RK4 step's map of the sensitivities.

    RK4 applied to the variational equations ``S' = A S + B`` with ``A`` and ``B``
    at the trajectory's own stages is the exact derivative of the RK4 step, so
    the Jacobian is that of the discrete model the fit minimizes.
    """
    wn, zeta, c, _, th0 = (float(v) for v in p[:5])
    m = len(steps)
    angle, rate = stages[:, :4] - th0, stages[:, 4:]
    cosine, sine, speed = np.cos(angle), np.sin(angle), np.abs(rate)
    a = np.zeros((m, 4, 2, 2))
    a[..., 0, 1] = 1.0
    a[..., 1, 0] = -wn * wn * cosine
    a[..., 1, 1] = -2.0 * zeta * wn - 2.0 * c * speed
    forcing = np.zeros((m, 4, 2, 7))
    forcing[..., 1, 0] = -2.0 * wn * sine - 2.0 * zeta * rate
    forcing[..., 1, 1] = -2.0 * wn * rate
    forcing[..., 1, 2] = -speed * rate
    forcing[..., 1, 3] = -signs[:, None]
    forcing[..., 1, 4] = wn * wn * cosine
    h = steps[:, None, None]
    eye = np.broadcast_to(np.eye(2), (m, 2, 2))
    m1, n1 = a[:, 0], forcing[:, 0]
    m2, n2 = a[:, 1] @ (eye + 0.5 * h * m1), a[:, 1] @ (0.5 * h * n1) + forcing[:, 1]
    m3, n3 = a[:, 2] @ (eye + 0.5 * h * m2), a[:, 2] @ (0.5 * h * n2) + forcing[:, 2]
    m4, n4 = a[:, 3] @ (eye + h * m3), a[:, 3] @ (h * n3) + forcing[:, 3]
    phi = eye + h / 6.0 * (m1 + 2.0 * m2 + 2.0 * m3 + m4)
    psi = h / 6.0 * (n1 + 2.0 * n2 + 2.0 * n3 + n4)
    return phi, psi


def _sequence(p, steps, stages, signs, marks):
    """The affine maps of the sensitivities in order: the steps', and each reversal's.

    A reversal multiplies the rate's sensitivity by ``f_after / f_before`` (the
    saltation ``(f_before - f_after) dt_e/dp`` with ``dt_e/dp = -S_rate / f_before``);
    sticking sets it to zero. Returns the maps, the index of the last map
    applied before each output (-1 for none) and whether the swing is stuck there.
    """
    events = [(count, data) for kind, count, data in marks if kind != "out"]
    total = len(steps) + len(events)
    phi, psi = np.zeros((total, 2, 2)), np.zeros((total, 2, 7))
    event_positions = np.array([count + k for k, (count, _) in enumerate(events)], dtype=int)
    is_step = np.ones(total, bool)
    is_step[event_positions] = False
    if len(steps):
        phi[is_step], psi[is_step] = _step_maps(p, steps, stages, signs)
    for position, (_, data) in zip(event_positions, events, strict=True):
        phi[position] = np.diag([1.0, 0.0 if data is None else data[1] / data[0]])
    outputs, frozen, done_events, stuck = [], [], 0, False
    for kind, count, _ in marks:
        if kind == "out":
            outputs.append(count + done_events - 1)
            frozen.append(stuck)
        else:
            done_events += 1
            stuck = stuck or kind == "stick"
    return phi, psi, outputs, frozen


def _compose(phi, psi):
    """Cumulative compositions of affine maps ``S -> phi S + psi`` (a log-depth parallel scan)."""
    phi, psi = phi.copy(), psi.copy()
    shift = 1
    while shift < len(phi):
        psi[shift:] = phi[shift:] @ psi[:-shift] + psi[shift:]
        phi[shift:] = phi[shift:] @ phi[:-shift]
        shift *= 2
    return phi, psi


def swing_trajectory(
    parameters, t, step: float, *, sensitivities: bool = True
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Angle and rate of the swing at the times ``t``, and their sensitivities to the parameters.

    Parameters
    ----------
    parameters : array_like
        ``(omega_n, zeta, c, mu, theta_0, theta_ref, t_ref)`` (see
        :data:`PARAMETERS`): natural frequency (rad/s), viscous damping ratio,
        drag (1/rad), dry friction (rad/s^2), rest angle (rad), and the
        extremum where the swing is at rest: its angle (rad) and time (s).
    t : array_like
        Output times (s), before and after ``t_ref``, in any order.
    step : float
        Largest integration step (s), e.g. 1/64 of the period.
    sensitivities : bool
        Whether to compute the sensitivities (else they are zeros).

    Returns
    -------
    angle, rate : numpy.ndarray
        ``theta`` (rad) and ``theta'`` (rad/s) at ``t``, shape (n,).
    angle_sensitivity, rate_sensitivity : numpy.ndarray
        Their derivatives with respect to the parameters, shape (n, 7).
    """
    p = np.asarray(parameters, dtype=float)
    h_max = float(step)
    t = np.asarray(t, dtype=float)
    angle, rate = np.empty(len(t)), np.empty(len(t))
    s_angle, s_rate = np.zeros((len(t), 7)), np.zeros((len(t), 7))
    for forward in (True, False):
        index = np.flatnonzero(t >= p[6]) if forward else np.flatnonzero(t < p[6])[::-1]
        if len(index) == 0:
            continue
        a, r, (steps, stages, signs, marks) = _march(p, t[index], h_max, forward)
        angle[index], rate[index] = a, r
        if not sensitivities:
            continue
        away = math.copysign(1.0, p[5] - p[4])
        s0 = -away if forward else away
        start = np.zeros((2, 7))
        start[0, 5] = 1.0  # d theta / d theta_ref
        # Moving t_ref moves the whole swing: d x / d t_ref = -f(x) at t_ref.
        start[1, 6] = p[0] ** 2 * math.sin(p[5] - p[4]) + p[3] * s0
        phi, psi, outputs, frozen = _sequence(p, steps, stages, signs, marks)
        phi, psi = _compose(np.r_[np.eye(2)[None], phi], np.r_[np.zeros((1, 2, 7)), psi])
        positions = np.asarray(outputs) + 1  # 0: the identity, before any map
        sens = phi[positions] @ start + psi[positions]
        s_angle[index] = sens[:, 0]
        s_rate[index] = np.where(np.asarray(frozen)[:, None], 0.0, sens[:, 1])
    return angle, rate, s_angle, s_rate
