"""What the thesis publishes about fractional-order systems (§5) and Bode's ideal loop (§6).

§5 prints no measured or computed number: its numbers are the bounds of two
ranges, stored here as printed, the order ``q`` of Matignon's criterion
(eq. 5.4, "0 < q < 1") and the exponent of Bode's ideal loop (§6,
"α < 0"). The rest are statements (:data:`CLAIMS`): the roles of ``y`` and
``u``, the indices of eq. 5.1, the pseudo-rational ``H(λ)`` (eq. 5.3), the
state space, the criterion and Fig. 42, and Bode's ideal loop, its phase
margin ``φ_m = π − απ/2`` and iso-damping. :func:`consistency_checks` puts
the printed bound on α against the thesis' own phase-margin formula. Keys
start with ``systems.`` (§5) or ``bode.`` (§6).
"""

from __future__ import annotations

import math

from .thesis_model import _claim, _thesis
from .values import ConsistencyCheck, PublishedClaim, PublishedValue

__all__ = ["VALUES", "CLAIMS", "consistency_checks"]

_ENTRIES = [
    _thesis(
        "systems.matignon_q_max",
        1.0,
        "",
        "§5, eq. 5.4",
        "upper end of the range of the order in Matignon's criterion, $0 < q < 1$",
        printed="1",
    ),
    _thesis(
        "bode.alpha_max",
        0.0,
        "",
        "§6",
        "bound on the exponent of Bode's ideal loop $(\\omega_{cg}/s)^\\alpha$, $\\alpha < 0$",
        printed="0",
    ),
]

#: Every number of the thesis' §5 and of the introduction of §6, by key.
VALUES: dict[str, PublishedValue] = {entry.key: entry for entry in _ENTRIES}

_CLAIMS = [
    _claim(
        "systems.input_output",
        "§5",
        "in $\\sum a \\mathcal{D}^{\\alpha} y(t) = \\sum b \\mathcal{D}^{\\beta} u(t)$, "
        "$y(t)$ is the input and $u(t)$ the output",
    ),
    _claim(
        "systems.commensurate",
        "§5",
        "the system is commensurate when every order is a multiple $k\\gamma$ of one order "
        "$\\gamma$",
    ),
    _claim(
        "systems.eq51_indices",
        "§5, eq. 5.1",
        "a commensurate system is "
        "$\\sum_{k=0}^n a_n \\mathcal{D}^{k\\gamma} y(t) = "
        "\\sum_{k=0}^m b_m \\mathcal{D}^{k\\gamma} u(t)$",
    ),
    _claim(
        "systems.pseudo_rational",
        "§5, eq. 5.3",
        "with $\\lambda = s^\\gamma$ the transfer function is the pseudo-rational "
        "$H(\\lambda) = \\sum b_k \\lambda^k / \\sum a_k \\lambda^k$",
    ),
    _claim(
        "systems.state_space",
        "§5",
        "from $H(\\lambda)$ the system has the state space "
        "$\\mathcal{D}^\\gamma x = Ax + Bu$, $y = Cx + Du$",
    ),
    _claim(
        "systems.matignon_eig",
        "§5, eq. 5.4",
        "the system is stable if $|\\arg(\\mathrm{eig}(H(\\lambda)))| > q\\pi/2$, "
        "$\\mathrm{eig}(H(\\lambda))$ being the eigenvalues of the matrix $H$",
    ),
    _claim(
        "systems.matignon_range",
        "§5, eq. 5.4",
        "the criterion holds for $0 < q < 1$",
    ),
    _claim(
        "systems.stable_region_extended",
        "§5, Fig. 42",
        "graphically, the stable region is extended as a function of $q\\pi/2$",
    ),
    _claim(
        "bode.closed_loop",
        "§6",
        "Bode's ideal transfer function is a closed loop whose performance does not depend on "
        "the gain of the feedback amplifier",
    ),
    _claim(
        "bode.flat_bode",
        "§6",
        "its Bode diagram is a horizontal line: the derivative with respect to frequency is zero",
    ),
    _claim(
        "bode.alpha_negative",
        "§6",
        "$G(s) = (\\omega_{cg}/s)^\\alpha$ with $\\alpha < 0$, $\\omega_{cg}$ the gain "
        "crossover frequency",
    ),
    _claim(
        "bode.phase_margin",
        "§6",
        "its phase margin is $\\phi_m = \\pi - \\alpha\\pi/2$",
    ),
    _claim(
        "bode.isodamping",
        "§6",
        "the ideal loop is robust to changes of the gain (iso-damping)",
    ),
]

#: Every claim of the thesis' §5 and of the introduction of §6, by key.
CLAIMS: dict[str, PublishedClaim] = {claim.key: claim for claim in _CLAIMS}


def _alpha_bound_from_phase_margin() -> float:
    """The largest α with a positive margin by the thesis' own φ_m = π − απ/2: α < 2."""
    return math.pi / (math.pi / 2)


def consistency_checks(section: str | None = None) -> list[ConsistencyCheck]:
    """The printed numbers of these sections recomputed from the thesis' other printed numbers.

    Parameters
    ----------
    section : str, optional
        Keep only checks of values from sections starting with this, e.g. ``"§6"``.

    Returns
    -------
    list of ConsistencyCheck
        In the order of the thesis.
    """
    checks = [
        ConsistencyCheck(
            VALUES["bode.alpha_max"],
            _alpha_bound_from_phase_margin(),
            "$\\phi_m = \\pi - \\alpha\\pi/2 > 0$, the thesis' own margin",
            "The thesis' formula gives a positive phase margin for α < 2, and one of at most π "
            "only for α ≥ 0: its α < 0 makes $\\phi_m > \\pi$ (a phase lead at the crossover, "
            "a differentiator), so the range must be 0 < α < 2.",
        ),
    ]
    if section is not None:
        checks = [c for c in checks if c.published.section.startswith(section)]
    return checks
