"""Fractional calculus and fractional-order systems.

* :mod:`~pendulab.fractional.mittag_leffler`: the Mittag-Leffler function
  E_{α,β}(z);
* :mod:`~pendulab.fractional.operators`: Grünwald–Letnikov, Riemann–Liouville,
  Caputo and conformable operators on uniformly sampled signals;
* :mod:`~pendulab.fractional.transfer_function`: :class:`FractionalTF`, a
  transfer function with real orders (exact frequency response, algebra,
  Matignon stability, Oustaloup approximation, exact commensurate responses);
* :mod:`~pendulab.fractional.oustaloup`: the Oustaloup and refined Oustaloup
  approximations of ``s^gamma`` as python-control transfer functions;
* :mod:`~pendulab.fractional.matignon`: Matignon's stability test in ``lambda = s^q``;
* :mod:`~pendulab.fractional.commensurate_response`: step and impulse responses of
  commensurate systems, exactly, by Mittag-Leffler partial fractions;
* :mod:`~pendulab.fractional.forced_response`: the exact response to a
  zero-order-hold input, as a sum of delayed step responses.
"""

from .commensurate_response import commensurate_impulse, commensurate_step
from .forced_response import zoh_forced_response
from .matignon import MATIGNON_MARGIN, matignon_stable, pseudo_polynomial_roots
from .mittag_leffler import mittag_leffler
from .operators import (
    caputo,
    conformable,
    fractional_integral,
    grunwald_letnikov,
    grunwald_letnikov_weights,
    riemann_liouville,
)
from .oustaloup import oustaloup, oustaloup_zpk
from .transfer_function import FractionalTF

__all__ = [
    "FractionalTF",
    "MATIGNON_MARGIN",
    "commensurate_impulse",
    "commensurate_step",
    "matignon_stable",
    "oustaloup",
    "oustaloup_zpk",
    "pseudo_polynomial_roots",
    "caputo",
    "conformable",
    "fractional_integral",
    "grunwald_letnikov",
    "grunwald_letnikov_weights",
    "mittag_leffler",
    "riemann_liouville",
    "zoh_forced_response",
]
