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

from __future__ import annotations

from .._lazy import attach

# Submodules load on first use (PEP 562), so that importing one of them, as the command
# line does, does not import every other one and its dependencies (sympy, for one).
#: Where each public name lives: ``name -> submodule``.
_SOURCES = {
    "PULSE_FORCE": "angle_loop",
    "PULSE_WIDTH": "angle_loop",
    "DisturbanceRejection": "angle_loop",
    "angle_loop_summary": "angle_loop",
    "angle_pid": "angle_loop",
    "disturbance_rejection": "angle_loop",
    "run_parameters": "angle_loop",
    "simulate_pulse": "angle_loop",
    "summarize_pulse": "angle_loop",
    "EquationsOfMotion": "derivation",
    "equations_difference": "derivation",
    "lagrange_equations": "derivation",
    "linearized_state_space_symbolic": "derivation",
    "newton_euler_equations": "derivation",
    "numeric_state_space": "derivation",
    "numeric_transfer_functions": "derivation",
    "q_expression": "derivation",
    "substitute_parameters": "derivation",
    "transfer_functions_symbolic": "derivation",
    "EQUILIBRIA": "equilibria",
    "equations_about": "equilibria",
    "printed_linear_model": "equilibria",
    "FeedbackLaw": "feedback_law",
    "TransferFunctionController": "feedback_law",
    "angle_feedback": "feedback_law",
    "as_feedback_law": "feedback_law",
    "closed_loop_poles": "feedback_law",
    "closed_loop_system": "feedback_law",
    "controller_transfer_function": "feedback_law",
    "state_feedback": "feedback_law",
    "FopidRejection": "fopid_loop",
    "angle_loop_transfer_function": "fopid_loop",
    "fopid_rejection": "fopid_loop",
    "oustaloup_law": "fopid_loop",
    "pulse_angle": "fopid_loop",
    "simulate_fopid_pulse": "fopid_loop",
    "order_sweep": "fopid_orders",
    "slow_unstable_pole": "fopid_orders",
    "PulseMetrics": "fopid_pulse",
    "pulse_metrics": "fopid_pulse",
    "gain_variation": "fopid_robustness",
    "iso_damping": "fopid_robustness",
    "mass_variation": "fopid_robustness",
    "noise_sensitivity": "fopid_robustness",
    "TuningConstraints": "fopid_tuning",
    "tune": "fopid_tuning",
    "FALL_ANGLE": "lqr_baseline",
    "LQR_INPUT_WEIGHT": "lqr_baseline",
    "LQR_STATE_WEIGHTS": "lqr_baseline",
    "compare_controllers": "lqr_baseline",
    "largest_initial_angle": "lqr_baseline",
    "lqr_law": "lqr_baseline",
    "survives": "lqr_baseline",
    "STATE_NAMES": "model",
    "THESIS_PARAMETERS": "model",
    "CartPoleParameters": "model",
    "cart_tf": "model",
    "cartpole_system": "model",
    "linear_state_space": "model",
    "pendulum_tf": "model",
    "REGIMES": "pendulum_physics",
    "LinearizationBreakdown": "pendulum_physics",
    "PhasePortrait": "pendulum_physics",
    "critical_damping": "pendulum_physics",
    "damping_regime": "pendulum_physics",
    "linear_pendulum": "pendulum_physics",
    "linearization_breakdown": "pendulum_physics",
    "linearization_error_angle": "pendulum_physics",
    "maclaurin_relative_error": "pendulum_physics",
    "maclaurin_remainder_bound": "pendulum_physics",
    "maclaurin_sin": "pendulum_physics",
    "oscillator_response": "pendulum_physics",
    "pendulum_energy": "pendulum_physics",
    "pendulum_period": "pendulum_physics",
    "phase_portrait": "pendulum_physics",
    "rod_natural_frequency": "pendulum_physics",
    "simulate_cartpole": "pendulum_physics",
    "simulate_pendulum": "pendulum_physics",
    "damped_frequency_symbolic": "pendulum_solutions",
    "pendulum_solution": "pendulum_solutions",
    "thesis_damped_frequency": "pendulum_solutions",
    "thesis_underdamped_solution": "pendulum_solutions",
    "NoiseResponse": "windup",
    "WindupResponse": "windup",
    "held_pendulum_release": "windup",
    "measurement_noise_force": "windup",
}
_SUBMODULES = ()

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


__getattr__, __dir__ = attach(__name__, _SOURCES, _SUBMODULES, __all__)
