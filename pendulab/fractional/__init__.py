"""Fractional calculus and fractional-order systems.

* :mod:`~pendulab.fractional.mittag_leffler`: the Mittag-Leffler function
  E_{α,β}(z);
* :mod:`~pendulab.fractional.operators`: Grünwald–Letnikov, Riemann–Liouville,
  Caputo and conformable operators on uniformly sampled signals;
* :mod:`~pendulab.fractional.transfer_function`: :class:`FractionalTF`, a
  transfer function with real orders (exact frequency response, algebra,
  Matignon stability, Oustaloup approximation, exact commensurate responses);
* :mod:`~pendulab.fractional.oustaloup`: the Oustaloup and refined Oustaloup
  approximations of ``s^gamma`` as python-control transfer functions or, for
  simulation, modal state spaces;
* :mod:`~pendulab.fractional.oustaloup_realization`: Oustaloup-approximated
  fractional systems, sums of terms (a FOPID) and loops realized as state
  spaces without expanded polynomials, and closed-loop poles by eigenvalues;
* :mod:`~pendulab.fractional.matignon`: Matignon's stability test in ``lambda = s^q``;
* :mod:`~pendulab.fractional.commensurate_response`: step and impulse responses of
  commensurate systems, exactly, by Mittag-Leffler partial fractions;
* :mod:`~pendulab.fractional.forced_response`: the exact response to a
  zero-order-hold input, as a sum of delayed step responses;
* :mod:`~pendulab.fractional.laplace_inversion`: exact inverse Laplace
  transforms for any real orders (poles on the principal sheet, counted by
  the argument principle, plus the Hankel integral along the cut);
* :mod:`~pendulab.fractional.fode`: linear fractional differential equations
  with Caputo initial conditions;
* :mod:`~pendulab.fractional.expression`: the text form ``"1/(s^0.5 + 1)"``;
* :mod:`~pendulab.fractional.frequency_plots`: Bode and Nyquist plots in the
  book's style, exact responses beside python-control ones;
* :mod:`~pendulab.fractional.state_space`: :class:`FractionalStateSpace`, the
  commensurate state space with Caputo initial conditions;
* :mod:`~pendulab.fractional.matignon_region`: the regions of the λ-plane
  (unstable, stable, hyper-damped) and the principal-sheet poles;
* :mod:`~pendulab.fractional.power_functions`: :class:`PowerSum`, sums of
  delayed powers with their exact fractional derivatives, integrals and
  Laplace transforms;
* :mod:`~pendulab.fractional.control_actions`: the fractional action K J^α on
  the square-wave and trapezoidal errors (thesis §6.1);
* :mod:`~pendulab.fractional.laplace_rules`: the Laplace transforms of the
  Riemann–Liouville and Caputo derivatives with their initial values;
* :mod:`~pendulab.fractional.memory`: the decay of the Grünwald–Letnikov
  weights and the short-memory error;
* :mod:`~pendulab.fractional.convergence`: observed orders of the operators;
* :mod:`~pendulab.fractional.oustaloup_error`: the Oustaloup filter's error
  against s^γ, by order and band, and its N → ∞ limit;
* :mod:`~pendulab.fractional.fopid`: the fractional PID (exact transfer
  function, discrete Grünwald–Letnikov implementation with short memory) and
  the sample-by-sample operators of the time solver.
"""

from .commensurate_response import commensurate_impulse, commensurate_step
from .control_actions import derivative_action, integral_action, square_wave_error, trapezoid_error
from .convergence import discretization_errors, observed_order
from .fode import solve_fode
from .fopid import FOPID, DiscreteFOPID, L1Derivative, ProductTrapezoid
from .forced_response import zoh_forced_response
from .frequency_plots import bode_plot, nyquist_plot
from .laplace_inversion import inverse_laplace, pole_region_stable, principal_poles
from .matignon import MATIGNON_MARGIN, matignon_stable, pseudo_polynomial_roots
from .matignon_region import (
    REGIONS,
    principal_sheet_poles,
    region_angles,
    region_polygons,
    root_regions,
)
from .mittag_leffler import mittag_leffler
from .operators import (
    caputo,
    conformable,
    fractional_integral,
    grunwald_letnikov,
    grunwald_letnikov_weights,
    riemann_liouville,
)
from .oustaloup import oustaloup, oustaloup_ss, oustaloup_zpk
from .oustaloup_error import OustaloupError, error_summary, error_table
from .oustaloup_realization import (
    closed_loop_poles,
    derivative_outputs,
    fractional_tf_ss,
    oustaloup_loop,
    oustaloup_terms_ss,
)
from .power_functions import PowerSum
from .state_space import EIGENVECTOR_CONDITION_LIMIT, FractionalStateSpace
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
    "inverse_laplace",
    "pole_region_stable",
    "principal_poles",
    "solve_fode",
    "bode_plot",
    "nyquist_plot",
    "FractionalStateSpace",
    "EIGENVECTOR_CONDITION_LIMIT",
    "REGIONS",
    "principal_sheet_poles",
    "region_angles",
    "region_polygons",
    "root_regions",
    "PowerSum",
    "derivative_action",
    "integral_action",
    "square_wave_error",
    "trapezoid_error",
    "discretization_errors",
    "observed_order",
    "OustaloupError",
    "error_summary",
    "error_table",
    "FOPID",
    "DiscreteFOPID",
    "L1Derivative",
    "ProductTrapezoid",
    "oustaloup_ss",
    "closed_loop_poles",
    "derivative_outputs",
    "fractional_tf_ss",
    "oustaloup_loop",
    "oustaloup_terms_ss",
]
