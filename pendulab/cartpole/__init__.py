"""The cart-pole of the thesis (§2–3): model, derivation and the pendulum physics before it.

* :mod:`~pendulab.cartpole.model`: the nonlinear ``nlsys``, its upright
  linearization (eq. 2.8.8) and the transfer functions ``P_pend`` and ``P_cart``;
* :mod:`~pendulab.cartpole.derivation`: Newton–Euler and Lagrange on sympy, and
  the symbolic linearization and transfer functions;
* :mod:`~pendulab.cartpole.pendulum_physics`: the harmonic oscillator, the simple
  and damped pendulum, phase portraits, the Maclaurin error of ``sin(theta)``,
  and nonlinear-vs-linear cart-pole simulation;
* :mod:`~pendulab.cartpole.feedback_law`: any linear controller (PID, LQR,
  later FOPID) as a law from the plant's state to the force, and the closed loop;
* :mod:`~pendulab.cartpole.angle_loop`: the thesis' disturbance-rejection run
  (1 N·s pulse on the angle loop) and its metrics;
* :mod:`~pendulab.cartpole.windup`: the held pendulum under a saturated PID,
  with and without clamping, and the derivative filter against noise;
* :mod:`~pendulab.cartpole.lqr_baseline`: a full-state LQR, and the largest
  initial angle each controller survives on the nonlinear plant;
* :mod:`~pendulab.cartpole.pendulum_solutions`: the linear pendulum solved by
  sympy, and the thesis' printed solution for comparison;
* :mod:`~pendulab.cartpole.equilibria`: the equations about the upright and the
  hanging equilibrium, and the thesis' printed linear model (eq. 2.7.24);
* :mod:`~pendulab.cartpole.fopid_loop`: the pulse run under a fractional PID,
  solved directly in the time domain (product integration, or the sampled
  Grünwald–Letnikov controller), exactly by inverse Laplace transforms, or
  through Oustaloup filters, with its stability by Matignon's test;
* :mod:`~pendulab.cartpole.fopid_pulse`: the exact pulse response on a grid
  dense where it is fast, and chapter 10's figures of merit;
* :mod:`~pendulab.cartpole.fopid_orders`: sweeps of (λ, μ), the thesis'
  effect table checked against them, and the slow unstable pole of λ < 1;
* :mod:`~pendulab.cartpole.fopid_tuning`: PID and FOPID tuned by one
  optimizer under one cost and one set of constraints;
* :mod:`~pendulab.cartpole.fopid_robustness`: iso-damping, loop-gain and
  pole-mass variations, and measurement noise.
"""

from .angle_loop import (
    PULSE_FORCE,
    PULSE_WIDTH,
    DisturbanceRejection,
    angle_loop_summary,
    angle_pid,
    disturbance_rejection,
    run_parameters,
    simulate_pulse,
    summarize_pulse,
)
from .derivation import (
    EquationsOfMotion,
    equations_difference,
    lagrange_equations,
    linearized_state_space_symbolic,
    newton_euler_equations,
    numeric_state_space,
    numeric_transfer_functions,
    q_expression,
    substitute_parameters,
    transfer_functions_symbolic,
)
from .equilibria import EQUILIBRIA, equations_about, printed_linear_model
from .feedback_law import (
    FeedbackLaw,
    TransferFunctionController,
    angle_feedback,
    as_feedback_law,
    closed_loop_poles,
    closed_loop_system,
    controller_transfer_function,
    state_feedback,
)
from .fopid_loop import (
    FopidRejection,
    angle_loop_transfer_function,
    fopid_rejection,
    oustaloup_law,
    pulse_angle,
    simulate_fopid_pulse,
)
from .fopid_orders import order_sweep, slow_unstable_pole
from .fopid_pulse import PulseMetrics, pulse_metrics
from .fopid_robustness import gain_variation, iso_damping, mass_variation, noise_sensitivity
from .fopid_tuning import TuningConstraints, tune
from .lqr_baseline import (
    FALL_ANGLE,
    LQR_INPUT_WEIGHT,
    LQR_STATE_WEIGHTS,
    compare_controllers,
    largest_initial_angle,
    lqr_law,
    survives,
)
from .model import (
    STATE_NAMES,
    THESIS_PARAMETERS,
    CartPoleParameters,
    cart_tf,
    cartpole_system,
    linear_state_space,
    pendulum_tf,
)
from .pendulum_physics import (
    REGIMES,
    LinearizationBreakdown,
    PhasePortrait,
    critical_damping,
    damping_regime,
    linear_pendulum,
    linearization_breakdown,
    linearization_error_angle,
    maclaurin_relative_error,
    maclaurin_remainder_bound,
    maclaurin_sin,
    oscillator_response,
    pendulum_energy,
    pendulum_period,
    phase_portrait,
    rod_natural_frequency,
    simulate_cartpole,
    simulate_pendulum,
)
from .pendulum_solutions import (
    damped_frequency_symbolic,
    pendulum_solution,
    thesis_damped_frequency,
    thesis_underdamped_solution,
)
from .windup import (
    NoiseResponse,
    WindupResponse,
    held_pendulum_release,
    measurement_noise_force,
)

__all__ = [
    # model
    "STATE_NAMES",
    "THESIS_PARAMETERS",
    "CartPoleParameters",
    "cart_tf",
    "cartpole_system",
    "linear_state_space",
    "pendulum_tf",
    # derivation
    "EquationsOfMotion",
    "equations_difference",
    "lagrange_equations",
    "linearized_state_space_symbolic",
    "newton_euler_equations",
    "numeric_state_space",
    "numeric_transfer_functions",
    "q_expression",
    "substitute_parameters",
    "transfer_functions_symbolic",
    # pendulum physics
    "REGIMES",
    "LinearizationBreakdown",
    "PhasePortrait",
    "critical_damping",
    "damping_regime",
    "linear_pendulum",
    "linearization_breakdown",
    "linearization_error_angle",
    "maclaurin_relative_error",
    "maclaurin_remainder_bound",
    "maclaurin_sin",
    "oscillator_response",
    "pendulum_energy",
    "pendulum_period",
    "phase_portrait",
    "rod_natural_frequency",
    "simulate_cartpole",
    "simulate_pendulum",
    "PULSE_FORCE",
    "PULSE_WIDTH",
    "DisturbanceRejection",
    "angle_loop_summary",
    "angle_pid",
    "disturbance_rejection",
    "run_parameters",
    "simulate_pulse",
    "summarize_pulse",
    "FopidRejection",
    "angle_loop_transfer_function",
    "fopid_rejection",
    "pulse_angle",
    "oustaloup_law",
    "simulate_fopid_pulse",
    "order_sweep",
    "slow_unstable_pole",
    "PulseMetrics",
    "pulse_metrics",
    "gain_variation",
    "iso_damping",
    "mass_variation",
    "noise_sensitivity",
    "TuningConstraints",
    "tune",
    "FeedbackLaw",
    "TransferFunctionController",
    "angle_feedback",
    "as_feedback_law",
    "closed_loop_poles",
    "closed_loop_system",
    "controller_transfer_function",
    "state_feedback",
    "FALL_ANGLE",
    "LQR_INPUT_WEIGHT",
    "LQR_STATE_WEIGHTS",
    "compare_controllers",
    "largest_initial_angle",
    "lqr_law",
    "survives",
    "WindupResponse",
    "held_pendulum_release",
    "NoiseResponse",
    "measurement_noise_force",
    "EQUILIBRIA",
    "equations_about",
    "printed_linear_model",
    "damped_frequency_symbolic",
    "pendulum_solution",
    "thesis_damped_frequency",
    "thesis_underdamped_solution",
]
