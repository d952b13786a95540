"""P, PI, PD and PID controllers: continuous design, discretization, and the code that runs them.

A controller is designed in continuous time,

    C(s) = kp + ki / s + kd s / (Tf s + 1),

(parallel form; ``Tf = 0`` is the unfiltered derivative of the lab report,
``Tf > 0`` adds the "regularizing pole" it proposes in §3.5). It is then
discretized for a sample time ``Ts`` by backward difference, Tustin or
zero-order hold. :meth:`PID.discretize` returns the discrete transfer
function (through :func:`control.sample_system` whenever ``C`` is proper);
:meth:`PID.implementation` returns the stateful difference equations a
microcontroller runs, with output saturation and integrator clamping.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import control as ct
import numpy as np
from scipy.signal import bilinear

__all__ = [
    "METHODS",
    "DiscreteController",
    "Controller",
    "PID",
    "DiscretePID",
    "difference_equation",
    "format_difference_equation",
]

#: Discretization methods, by the names :func:`control.sample_system` uses.
METHODS = ("backward_diff", "tustin", "zoh")


def _check_method(method: str) -> str:
    if method not in METHODS:
        raise ValueError(
            f"unknown discretization method {method!r}; expected one of {', '.join(METHODS)}"
        )
    return method


@runtime_checkable
class DiscreteController(Protocol):
    """What a sampled loop needs of a controller: a sample time, a reset and an update.

    One update runs per sample. :class:`DiscretePID` satisfies it; so can any
    other implementation (for example a fractional-order controller with a
    short memory).

    Attributes
    ----------
    sample_time : float
        Sample time ``Ts`` at which :meth:`update` is called (s).
    """

    sample_time: float

    def reset(self) -> None:
        """Return to the initial state (zero memory)."""

    def update(self, error: float) -> float:
        """Take the error ``e[k]`` and return the command ``u[k]``.

        Parameters
        ----------
        error : float
            Error ``e[k]`` at the current sample (rad).

        Returns
        -------
        float
            Command ``u[k]`` for the current sample (rad).
        """


@runtime_checkable
class Controller(Protocol):
    """A continuous-time controller design: a name, a frequency response and an implementation.

    The implementation is the sampled (discrete) controller that runs the
    design. :class:`PID` satisfies it.
    """

    @property
    def name(self) -> str:
        """A short label, e.g. ``"PID"``."""

    def frequency_response(self, omega) -> ct.FrequencyResponseData:
        """``C(j omega)`` at the given frequencies.

        Parameters
        ----------
        omega : array_like
            Frequencies (rad/s).

        Returns
        -------
        control.FrequencyResponseData
            The complex response ``C(j omega)`` at ``omega`` (command rad per
            rad of error).
        """

    def implementation(self, sample_time: float, method: str) -> DiscreteController:
        """The difference equations that run at sample time ``sample_time``.

        Parameters
        ----------
        sample_time : float
            Sample time ``Ts`` (s).
        method : {"backward_diff", "tustin", "zoh"}
            Discretization method, one of :data:`METHODS`.

        Returns
        -------
        DiscreteController
            The stateful discrete controller, reset to zero memory.
        """


def _substitute(
    num: np.ndarray, den: np.ndarray, a: np.ndarray, b: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """``N(s)/D(s)`` with ``s = a(z)/b(z)``, as polynomials in ``z`` (highest power first)."""
    degree = max(len(num), len(den)) - 1

    def transform(poly):
        # Multiply through by b(z)**degree: s**k -> a**k b**(degree - k).
        result = np.zeros(1)
        for k, coefficient in enumerate(poly[::-1]):  # coefficient of s**k
            result = np.polyadd(
                result, coefficient * np.polymul(_power(a, k), _power(b, degree - k))
            )
        return result

    return transform(np.asarray(num, float)), transform(np.asarray(den, float))


def _power(poly: np.ndarray, k: int) -> np.ndarray:
    result = np.array([1.0])
    for _ in range(k):
        result = np.polymul(result, poly)
    return result


@dataclass(frozen=True)
class PID:
    """A parallel PID controller with optional derivative filter and output limit.

    Attributes
    ----------
    kp : float
        Proportional gain (rad of command per rad of error).
    ki : float
        Integral gain (1/s).
    kd : float
        Derivative gain (s).
    derivative_filter : float
        Time constant ``Tf`` of the derivative filter ``kd s / (Tf s + 1)`` (s);
        0 for an unfiltered derivative.
    output_limit : float or None
        Symmetric saturation of the command (same unit as the command);
        ``None`` (the default) for none. The servo-pendulum's limit is
        :data:`pendulab.servo_pendulum.models.COMMAND_LIMIT`.
    """

    kp: float = 0.0
    ki: float = 0.0
    kd: float = 0.0
    derivative_filter: float = 0.0
    output_limit: float | None = None

    def __post_init__(self):
        if self.derivative_filter < 0:
            raise ValueError(f"derivative_filter must be >= 0 s, got {self.derivative_filter:g}")
        if self.output_limit is not None and self.output_limit <= 0:
            raise ValueError(f"output_limit must be positive, got {self.output_limit:g}")

    @property
    def name(self) -> str:
        """``"P"``, ``"PI"``, ``"PD"`` or ``"PID"`` (``"+filter"`` for a filtered derivative)."""
        letters = "P" + ("I" if self.ki else "") + ("D" if self.kd else "")
        return letters + ("+filter" if self.kd and self.derivative_filter else "")

    @property
    def is_proper(self) -> bool:
        """False for an unfiltered derivative, whose transfer function grows without bound."""
        return not (self.kd and self.derivative_filter == 0)

    def transfer_function(self) -> ct.TransferFunction:
        """The continuous ``C(s)`` (improper if the derivative is unfiltered).

        Returns
        -------
        control.TransferFunction
            ``C(s)`` from error ``e`` (rad) to command ``u`` (rad), in
            parallel form over the common denominator ``s (Tf s + 1)``.
        """
        Tf = self.derivative_filter
        # kp + ki/s + kd s/(Tf s + 1) over the common denominator s (Tf s + 1).
        den = np.polymul([1.0, 0.0] if self.ki else [1.0], [Tf, 1.0] if self.kd else [1.0])
        num = self.kp * den
        if self.ki:
            num = np.polyadd(num, self.ki * np.array([Tf, 1.0] if self.kd else [1.0]))
        if self.kd:
            num = np.polyadd(
                num, self.kd * np.polymul([1.0, 0.0], [1.0, 0.0] if self.ki else [1.0])
            )
        return ct.tf(_trim(num), _trim(den), inputs="e", outputs="u", name=self.name)

    def discretize(self, sample_time: float, method: str = "tustin") -> ct.TransferFunction:
        """Discrete ``C(z)`` for sample time ``Ts`` (s).

        Proper controllers go through :func:`control.sample_system`. An
        unfiltered derivative has no ZOH equivalent; for backward difference
        and Tustin the substitution ``s = (z - 1)/(Ts z)`` or
        ``s = (2/Ts)(z - 1)/(z + 1)`` is applied to ``C(s)`` directly.

        Parameters
        ----------
        sample_time : float
            Sample time ``Ts`` (s).
        method : {"backward_diff", "tustin", "zoh"}, default "tustin"
            Discretization method, one of :data:`METHODS`.

        Returns
        -------
        control.TransferFunction
            Discrete ``C(z)`` from error ``e`` (rad) to command ``u`` (rad),
            with sample time ``Ts``.

        Raises
        ------
        ValueError
            If ``method`` is unknown, or is ``"zoh"`` for an unfiltered
            derivative.
        """
        _check_method(method)
        continuous = self.transfer_function()
        if not self.ki and not self.kd:
            return ct.tf(
                [self.kp],
                [1.0],
                sample_time,
                inputs="e",
                outputs="u",
                name=f"{self.name} ({method})",
            )
        if self.is_proper:
            # sample_system goes through a state-space realization; minreal (on a transfer
            # function, so no slycot needed) removes the pole-zero pairs that adds.
            discrete = ct.minreal(
                ct.sample_system(continuous, sample_time, method=method), verbose=False
            )
            return ct.tf(
                discrete.num[0][0],
                discrete.den[0][0],
                sample_time,
                inputs="e",
                outputs="u",
                name=f"{self.name} ({method})",
            )
        if method == "zoh":
            raise ValueError(
                "an unfiltered derivative has no zero-order-hold equivalent; "
                "add a derivative filter (derivative_filter > 0)"
            )
        num, den = continuous.num[0][0], continuous.den[0][0]
        if method == "tustin":
            num, den = bilinear(num, den, fs=1.0 / sample_time)
        else:
            # scipy and python-control discretize only proper systems by backward
            # difference; substitute s = (z - 1) / (Ts z) in the polynomials instead.
            num, den = _substitute(num, den, np.array([1.0, -1.0]), np.array([sample_time, 0.0]))
        return ct.tf(
            num / den[0],
            den / den[0],
            sample_time,
            inputs="e",
            outputs="u",
            name=f"{self.name} ({method})",
        )

    def frequency_response(self, omega) -> ct.FrequencyResponseData:
        """``C(j omega)`` of the continuous design.

        Parameters
        ----------
        omega : array_like
            Frequencies (rad/s).

        Returns
        -------
        control.FrequencyResponseData
            The complex response ``C(j omega)`` at ``omega`` (command rad per
            rad of error).
        """
        return self.transfer_function().frequency_response(np.asarray(omega, dtype=float))

    def implementation(self, sample_time: float, method: str = "tustin") -> DiscretePID:
        """The stateful discrete controller (see :class:`DiscretePID`).

        Parameters
        ----------
        sample_time : float
            Sample time ``Ts`` (s).
        method : {"backward_diff", "tustin", "zoh"}, default "tustin"
            Discretization method, one of :data:`METHODS`.

        Returns
        -------
        DiscretePID
            The difference equations of this controller, reset to zero memory.
        """
        return DiscretePID(self, sample_time, method)


def _trim(poly) -> np.ndarray:
    poly = np.atleast_1d(np.asarray(poly, dtype=float))
    nonzero = np.flatnonzero(poly)
    return poly[nonzero[0] :] if len(nonzero) else np.zeros(1)


class DiscretePID:
    """The difference equations of a :class:`PID` at sample time ``Ts``.

    Each term is discretized on its own, so that the integrator can be
    clamped (anti-windup) and the output saturated::

        P[k] = kp e[k]
        I[k] = I[k-1] + ki Ts e[k]                     (backward difference)
             = I[k-1] + ki Ts (e[k] + e[k-1]) / 2       (Tustin)
             = I[k-1] + ki Ts e[k-1]                    (zero-order hold)
        D[k] = alpha D[k-1] + beta (e[k] - e[k-1])
        u[k] = sat(P[k] + I[k] + D[k])

    with ``alpha = Tf/(Tf + Ts)``, ``beta = kd/(Tf + Ts)`` (backward);
    ``alpha = (2Tf - Ts)/(2Tf + Ts)``, ``beta = 2kd/(2Tf + Ts)`` (Tustin);
    ``alpha = exp(-Ts/Tf)``, ``beta = kd/Tf`` (ZOH). Clamping: when the
    unsaturated output is beyond the limit and the error would push it
    further, the integrator keeps its previous value. Without saturation the
    input-output map is exactly :meth:`PID.discretize`.

    Parameters
    ----------
    pid : PID
        The continuous design to implement.
    sample_time : float
        Sample time ``Ts`` (s).
    method : {"backward_diff", "tustin", "zoh"}, default "tustin"
        Discretization method, one of :data:`METHODS`.
    """

    def __init__(self, pid: PID, sample_time: float, method: str = "tustin"):
        self.pid = pid
        self.sample_time = float(sample_time)
        self.method = _check_method(method)
        Ts, Tf, kd = self.sample_time, pid.derivative_filter, pid.kd
        if method == "zoh" and kd and Tf == 0:
            raise ValueError(
                "an unfiltered derivative has no zero-order-hold equivalent; "
                "add a derivative filter"
            )
        if method == "backward_diff":
            self.alpha, self.beta = Tf / (Tf + Ts), kd / (Tf + Ts)
        elif method == "tustin":
            self.alpha, self.beta = (2 * Tf - Ts) / (2 * Tf + Ts), 2 * kd / (2 * Tf + Ts)
        else:
            self.alpha, self.beta = (np.exp(-Ts / Tf), kd / Tf) if kd else (0.0, 0.0)
        self.reset()

    def reset(self) -> None:
        """Zero the integrator, the derivative and the stored error."""
        self.integral = 0.0
        self.derivative = 0.0
        self.previous_error = 0.0

    def update(self, error: float) -> float:
        """One sample: take ``e[k]`` (rad), return ``u[k]`` (rad, saturated).

        Parameters
        ----------
        error : float
            Error ``e[k]`` at the current sample (rad).

        Returns
        -------
        float
            Command ``u[k]`` (rad), saturated to ``pid.output_limit`` if set.
        """
        pid, Ts = self.pid, self.sample_time
        if self.method == "backward_diff":
            increment = pid.ki * Ts * error
        elif self.method == "tustin":
            increment = pid.ki * Ts * 0.5 * (error + self.previous_error)
        else:
            increment = pid.ki * Ts * self.previous_error
        integral = self.integral + increment
        derivative = self.alpha * self.derivative + self.beta * (error - self.previous_error)
        unsaturated = pid.kp * error + integral + derivative
        output = unsaturated
        limit = pid.output_limit
        if limit is not None and abs(unsaturated) > limit:
            output = float(np.clip(unsaturated, -limit, limit))
            if np.sign(increment) == np.sign(unsaturated):
                integral = self.integral  # clamp: do not integrate further into saturation
        self.integral, self.derivative, self.previous_error = integral, derivative, error
        return float(output)

    def c_code(self, function_name: str = "controller_update") -> str:
        """A C function running these difference equations (floats, static state).

        Parameters
        ----------
        function_name : str, default "controller_update"
            Name of the generated C function, ``float name(float e)``.

        Returns
        -------
        str
            The C source of the function, one statement per line; it takes
            the error (rad) and returns the command (rad).
        """
        pid, Ts = self.pid, self.sample_time
        f = _c_float
        has_i, has_d = pid.ki != 0, pid.kd != 0
        filtered = has_d and self.alpha != 0
        if self.method == "backward_diff":
            increment = f"{f(pid.ki * Ts)} * e"
        elif self.method == "tustin":
            increment = f"{f(pid.ki * Ts * 0.5)} * (e + e_prev)"
        else:
            increment = f"{f(pid.ki * Ts)} * e_prev"
        needs_previous = has_d or (has_i and self.method != "backward_diff")
        # Only the states and terms this controller has: no dead integrator or derivative.
        states = [
            name
            for name, used in (
                ("integral", has_i),
                ("derivative", filtered),
                ("e_prev", needs_previous),
            )
            if used
        ]
        gains = [f"kp = {pid.kp:g}"]
        gains += [f"ki = {pid.ki:g} 1/s"] if pid.ki else []
        gains += [f"kd = {pid.kd:g} s"] if pid.kd else []
        gains += [f"Tf = {pid.derivative_filter:g} s"] if pid.kd and pid.derivative_filter else []
        lines = [
            f"/* {pid.name} controller, Ts = {Ts:g} s, {self.method}:",
            f"   {', '.join(gains)}. */",
            f"float {function_name}(float e)",
            "{",
        ]
        if states:
            lines.append("    static float " + ", ".join(f"{n} = 0.0f" for n in states) + ";")
        terms = [f"{f(pid.kp)} * e"]
        if has_i:
            lines += [
                f"    float increment = {increment};",
                "    float i_next = integral + increment;",
            ]
            terms.append("i_next")
        if has_d:
            memory = f"{f(self.alpha)} * derivative + " if filtered else ""
            lines.append(f"    float d_next = {memory}{f(self.beta)} * (e - e_prev);")
            terms.append("d_next")
        lines.append(f"    float u = {' + '.join(terms)};")
        if pid.output_limit is not None:
            lines += [
                f"    const float limit = {f(pid.output_limit)};  /* rad */",
                "    if (u > limit || u < -limit) {",
            ]
            if has_i:
                lines += [
                    "        /* clamping anti-windup: do not integrate further into saturation */",
                    "        if ((increment > 0.0f && u > 0.0f) "
                    "|| (increment < 0.0f && u < 0.0f)) {",
                    "            i_next = integral;",
                    "        }",
                ]
            lines += ["        u = u > limit ? limit : -limit;", "    }"]
        updates = {"integral": "integral = i_next;", "derivative": "derivative = d_next;"}
        updates["e_prev"] = "e_prev = e;"
        if states:
            lines.append("    " + " ".join(updates[n] for n in states))
        lines += ["    return u;", "}"]
        return "\n".join(lines)


def _c_float(value: float) -> str:
    """A C float literal: ``-0.4f``, ``0.0f``, ``1e-05f`` (always with a point or exponent)."""
    text = f"{float(value):.9g}"
    if not any(c in text for c in ".e"):
        text += ".0"
    return f"({text}f)" if text.startswith("-") else f"{text}f"


def difference_equation(controller: ct.TransferFunction) -> tuple[np.ndarray, np.ndarray]:
    """``(b, a)`` of ``u[k] = sum b_i e[k-i] - sum_{i>=1} a_i u[k-i]`` for a discrete ``C(z)``.

    Coefficients are in powers of ``z^-1`` with ``a[0] = 1``.

    Parameters
    ----------
    controller : control.TransferFunction
        A discrete-time, single-input single-output ``C(z)``.

    Returns
    -------
    b : numpy.ndarray
        Numerator coefficients, padded to the denominator's length (command
        per unit of error, e.g. rad/rad).
    a : numpy.ndarray
        Denominator coefficients, normalized so that ``a[0] = 1``
        (dimensionless).

    Raises
    ------
    ValueError
        If ``controller`` is a continuous-time transfer function.
    """
    if controller.isctime():
        raise ValueError("difference_equation needs a discrete-time transfer function")
    num = np.asarray(controller.num[0][0], float)
    den = np.asarray(controller.den[0][0], float)
    # Pad the numerator to the denominator's degree (powers of z^-1).
    num = np.concatenate([np.zeros(len(den) - len(num)), num])
    return num / den[0], den / den[0]


def format_difference_equation(
    controller: ct.TransferFunction, digits: int = 6, *, unicode: bool = True
) -> str:
    """The difference equation of a discrete ``C(z)`` as one line of text.

    Parameters
    ----------
    controller : control.TransferFunction
        A discrete-time, single-input single-output ``C(z)``.
    digits : int, default 6
        Significant digits of the printed coefficients; coefficients within
        ``10**-digits`` of 1 in magnitude are printed without a factor.
    unicode : bool, default True
        Write minus signs as Unicode minus (``−``), as the book prints them:
        ``u[k] = −0.45 e[k] + 0.4 e[k−1] + u[k−1]``. With False the text is
        plain ASCII (``-``), e.g. for a comment in C code.

    Returns
    -------
    str
        ``"u[k] = ..."`` in terms of ``e[k-i]`` and ``u[k-i]``.
    """
    b, a = difference_equation(controller)
    minus = "−" if unicode else "-"

    def term(coefficient, signal, lag, first):
        if coefficient == 0:
            return ""
        sign = minus if coefficient < 0 else ("" if first else "+")
        index = "k" if lag == 0 else f"k{minus}{lag}"
        magnitude = (
            ""
            if np.isclose(abs(coefficient), 1.0, rtol=0, atol=10.0**-digits)
            else f"{abs(coefficient):.{digits}g} "
        )
        return (
            f"{' ' if not first else ''}{sign}{' ' if not first else ''}"
            f"{magnitude}{signal}[{index}]"
        )

    parts = []
    for lag, coefficient in enumerate(b):
        parts.append(term(coefficient, "e", lag, not any(parts)))
    for lag, coefficient in enumerate(a[1:], start=1):
        parts.append(term(-coefficient, "u", lag, not any(parts)))
    return "u[k] = " + "".join(p for p in parts if p).strip()
