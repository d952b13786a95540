"""The Spanish terms of the two documents and their English equivalents, for the glossary.

Each term is written exactly as the documents write it (every form, for
each document that uses it), with the English the book uses and the
pattern that finds that English in the chapters' prose.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

__all__ = ["Term", "TERMS"]


@dataclass(frozen=True)
class Term:
    """A Spanish term of the documents and its English equivalent.

    Attributes
    ----------
    english : str
        The English term the book uses, e.g. ``"settling time"``.
    definition : str
        One sentence saying what it is (MyST markup allowed).
    lab_report : tuple of str
        The term as the lab report writes it (each form it uses); empty if
        it does not use it.
    thesis : tuple of str
        The term as the thesis writes it; empty if it does not use it.
    pattern : str
        A regular expression (case-insensitive) that finds the English term
        in the chapters' prose; by default the English words, a space or a
        hyphen between them, with an optional plural.
    """

    english: str
    definition: str
    lab_report: tuple[str, ...] = ()
    thesis: tuple[str, ...] = ()
    pattern: str = ""

    def __post_init__(self):
        if not (self.lab_report or self.thesis):
            raise ValueError(f"term {self.english!r}: no document uses it")
        re.compile(self.regex)

    @property
    def spanish(self) -> tuple[str, ...]:
        """Every Spanish form, the lab report's first, each once."""
        return tuple(dict.fromkeys(self.lab_report + self.thesis))

    @property
    def regex(self) -> str:
        """The pattern that finds the English term (:attr:`pattern`, or the default one)."""
        if self.pattern:
            return self.pattern
        words = [re.escape(word) for word in self.english.split()]
        return r"\b" + r"[ -]".join(words) + r"(?:s|es)?\b"


_T = Term

#: The glossary's terms, in no particular order (the glossary sorts them).
TERMS: tuple[Term, ...] = (
    _T(
        "overshoot",
        "How far a step response goes past its final value, as a fraction of the step.",
        ("sobrepico", "sobre pico"),
        ("sobrepaso", "sobre paso"),
    ),
    _T(
        "settling time",
        "The time after which a response stays within a band (often 2 %) around its final value.",
        ("tiempo de establecimiento",),
        ("tiempo de estabilización",),
    ),
    _T(
        "rise time",
        "The time a step response takes to rise through most of the step (10 % to 90 %, often).",
        thesis=("tiempo de subida",),
    ),
    _T(
        "dead time",
        "A pure delay between a command and the plant's first reaction to it.",
        ("retardo",),
        ("retraso",),
        pattern=r"\bdead[ -]times?\b|\bdelays?\b",
    ),
    _T(
        "closed loop",
        "The plant with its controller and the feedback of the measured output.",
        ("lazo cerrado",),
        ("lazo cerrado",),
    ),
    _T(
        "open loop",
        "The controller and the plant in series, without the feedback: its Bode diagram gives the "
        "margins.",
        thesis=("lazo abierto",),
    ),
    _T(
        "gain",
        "A constant factor of a transfer function or a controller ($k_p$, $k_i$, $k_d$).",
        ("ganancia",),
        ("ganancia",),
        pattern=r"\bgains?\b",
    ),
    _T(
        "pole",
        "A root of a transfer function's denominator: an eigenvalue of the system.",
        ("polo",),
        ("polo",),
        pattern=r"(?<![-‑])\bpoles?\b",
    ),
    _T(
        "zero",
        "A root of a transfer function's numerator.",
        ("cero",),
        ("cero",),
        pattern=r"\bzeros\b",
    ),
    _T(
        "damping",
        "The loss of energy that makes an oscillation die out.",
        ("amortiguamiento",),
        ("amortiguamiento", "amortiguación"),
        pattern=r"\bdamping\b",
    ),
    _T(
        "damping ratio",
        "$\\zeta$ of $s^2 + 2\\zeta\\omega_n s + \\omega_n^2$: 1 is critical damping, below 1 the "
        "response oscillates.",
        thesis=("razón de amortiguación",),
    ),
    _T(
        "critically damped",
        "Damped just enough not to oscillate: a double real pole.",
        ("críticamente amortiguado",),
    ),
    _T(
        "underdamped",
        "Damped too little to stop oscillating at once: a pair of complex poles.",
        ("subamortiguado",),
    ),
    _T(
        "natural frequency",
        "$\\omega_n$, the frequency at which an undamped second-order system oscillates.",
        ("frecuencia natural",),
        ("frecuencia natural",),
    ),
    _T(
        "transfer function",
        "The Laplace transform of the output over that of the input, from rest.",
        ("función de transferencia",),
        ("función de transferencia",),
    ),
    _T(
        "state space",
        "A model as first-order equations $\\dot x = Ax + Bu$, $y = Cx + Du$ in a state $x$.",
        ("espacio de estados",),
        ("espacio de estados",),
    ),
    _T(
        "step response",
        "The output when the input jumps from 0 to a constant.",
        ("respuesta al escalón",),
    ),
    _T(
        "impulse response",
        "The output after a short, strong input (an impulse), from rest.",
        ("respuesta al impulso",),
        ("respuesta al impulso",),
    ),
    _T(
        "initial conditions",
        "The state a system starts from (angle and angular velocity, for a pendulum).",
        ("condiciones iniciales",),
        ("condiciones iniciales",),
        pattern=r"\binitial conditions?\b",
    ),
    _T(
        "plant",
        "The system being controlled.",
        ("planta",),
        ("planta",),
        pattern=r"\bplants?\b",
    ),
    _T(
        "controller",
        "What computes the command from the error between reference and measurement.",
        ("controlador",),
        ("controlador",),
    ),
    _T(
        "proportional controller",
        "A controller whose command is proportional to the error, $u = k_p e$.",
        ("controlador proporcional",),
        ("controlador proporcional",),
        pattern=r"\bproportional (?:control\w*|gains?)\b",
    ),
    _T(
        "integral action",
        "The part of a controller that integrates the error, $k_i/s$.",
        ("acción integral",),
        ("acción integral",),
    ),
    _T(
        "derivative action",
        "The part of a controller that differentiates the error, $k_d s$.",
        thesis=("acción derivativa",),
    ),
    _T(
        "servo",
        "The position-controlled motor that turns the arm from which the pendulum hangs.",
        ("servomotor",),
        pattern=r"\bservos?\b",
    ),
    _T(
        "pendulum",
        "A mass that swings about a pivot.",
        ("péndulo",),
        ("péndulo",),
        pattern=r"\bpendul(?:um|a)\b",
    ),
    _T(
        "inverted pendulum",
        "A pendulum balanced above its pivot, where it is unstable.",
        thesis=("péndulo invertido",),
    ),
    _T(
        "cart",
        "The carriage that moves along a rail and carries the pivot of the thesis' pendulum.",
        thesis=("carro",),
        pattern=r"\bcarts?\b",
    ),
    _T(
        "arm",
        "The servo's arm, which carries the lab report's pendulum.",
        ("brazo",),
        pattern=r"\barms?\b",
    ),
    _T(
        "command",
        "The control action: the controller's output, the plant's input.",
        ("acción de control",),
        ("acción de control",),
        pattern=r"\bcommands?\b|\bcontrol actions?\b",
    ),
    _T(
        "bandwidth",
        "The range of frequencies that a loop follows; it bounds how fast the loop can be.",
        ("ancho de banda",),
    ),
    _T(
        "phase margin",
        "How much more phase lag the open loop can take, at its crossover, before instability.",
        ("margen de fase",),
        ("margen de fase",),
    ),
    _T(
        "gain margin",
        "By how much the open loop's gain can grow, where its phase is −180°, before instability.",
        thesis=("margen de ganancia",),
    ),
    _T(
        "crossover frequency",
        "Where the open loop's magnitude crosses 0 dB.",
        ("frecuencia de cruce por cero",),
        pattern=r"\bcrossovers?\b",
    ),
    _T(
        "Bode diagram",
        "Magnitude (in dB) and phase of a frequency response against the logarithm of frequency.",
        ("diagrama de Bode",),
        ("diagrama de Bode",),
        pattern=r"\bBode\b",
    ),
    _T(
        "root locus",
        "The paths of a loop's poles as a gain grows; the thesis' *colocación de polos*.",
        thesis=("colocación de polos",),
        pattern=r"\broot[ -]locus\b",
    ),
    _T(
        "equilibrium",
        "A state the system stays in when left alone (hanging, or upright).",
        ("punto de equilibrio",),
        ("punto de equilibrio",),
        pattern=r"\bequilibri(?:um|a)\b",
    ),
    _T(
        "stability",
        "Every pole in the left half-plane: a disturbed system returns to rest.",
        ("estabilidad",),
        ("estabilidad", "inestable"),
        pattern=r"\bstability\b",
    ),
    _T(
        "half-plane",
        "The left (stable) or right (unstable) half of the complex $s$-plane.",
        ("semiplano izquierdo",),
        ("semi plano derecho",),
    ),
    _T(
        "minimum phase",
        "Without zeros (or dead time) in the right half-plane; the lab report's plant is not.",
        ("fase no mínima",),
        ("fase mínima",),
        pattern=r"\bminimum[ -]phase\b",
    ),
    _T(
        "feedback",
        "Measuring the output and subtracting it from the reference.",
        thesis=("realimentación",),
    ),
    _T(
        "steady-state error",
        "The error left once the transients have died out.",
        thesis=("error de estado estacionario",),
        pattern=r"\bsteady[ -]state errors?\b",
    ),
    _T(
        "disturbance",
        "An input the controller does not choose, such as a push on the pendulum.",
        ("perturbación",),
        ("perturbación",),
    ),
    _T(
        "saturation",
        "The limit of what an actuator can do; a command beyond it is clipped.",
        ("saturación",),
        ("saturación",),
        pattern=r"\bsaturat\w*",
    ),
    _T(
        "tuning",
        "Choosing a controller's gains (and, for a FOPID, its orders).",
        thesis=("afinamiento", "sintonización"),
    ),
    _T(
        "least squares",
        "Choosing parameters that minimize the sum of squared errors of a fit.",
        ("mínimos cuadrados",),
    ),
    _T(
        "difference equation",
        "A recurrence that gives each sample from the previous ones: a discrete-time model.",
        ("ecuación en diferencias",),
    ),
    _T(
        "characteristic polynomial",
        "The denominator of a transfer function (or $\\det(sI - A)$), whose roots are the poles.",
        ("polinomio característico",),
        ("polinomio característico", "ecuación característica"),
        pattern=r"\bcharacteristic (?:polynomials?|equations?)\b",
    ),
    _T(
        "Laplace transform",
        "$F(s) = \\int_0^\\infty f(t)\\,e^{-st}\\,dt$, which turns linear differential equations "
        "into algebra.",
        ("transformada de Laplace",),
        ("transformada de Laplace",),
    ),
    _T(
        "Tustin",
        "The bilinear transform $s \\approx (2/T_s)(z - 1)/(z + 1)$, a way to discretize a "
        "controller.",
        ("transformada bilineal",),
        pattern=r"\bTustin\b",
    ),
    _T(
        "backward difference",
        "The discretization $s \\approx (1 - z^{-1})/T_s$.",
        ("diferencias hacia atrás",),
    ),
    _T(
        "discretization",
        "Turning a continuous-time controller into one that runs once per sample.",
        ("discretización",),
        pattern=r"\bdiscreti[sz]\w*",
    ),
    _T(
        "half a sample",
        "The average delay that sampling and a zero-order hold add: $T_s/2$.",
        ("media muestra",),
    ),
    _T(
        "complementary filter",
        "A blend of the accelerometer's angle (low-passed) and the integrated gyroscope's "
        "(high-passed).",
        ("filtro complementario",),
    ),
    _T(
        "bias",
        "A constant offset of a sensor's reading (the gyroscope's, in the lab report).",
        ("sesgo",),
        pattern=r"\b(?:gyro|sensor)(?:'s)?[ -]bias\b",
    ),
    _T(
        "linearization",
        "Replacing a nonlinear model by its first-order Taylor expansion about an equilibrium.",
        thesis=("linealización",),
        pattern=r"\blineari[sz]\w*",
    ),
    _T(
        "fractional calculus",
        "Derivatives and integrals of non-integer order.",
        thesis=("cálculo fraccionario",),
    ),
    _T(
        "fractional order",
        "A non-integer order of a derivative, an integral or a system.",
        thesis=("orden fraccionario",),
        pattern=r"\bfractional[ -]orders?\b",
    ),
    _T(
        "FOPID",
        "The fractional-order PID controller $k_p + k_i s^{-\\lambda} + k_d s^{\\mu}$.",
        thesis=("PID fraccionario",),
        pattern=r"\bFOPID\b|\bfractional(?:-order)? PID\b",
    ),
    _T(
        "Oustaloup filter",
        "An integer-order approximation of $s^\\alpha$ over a band of frequencies.",
        thesis=("filtro Oustaloup",),
        pattern=r"\bOustaloup\b",
    ),
)
