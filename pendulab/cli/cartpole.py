"""The ``cartpole`` command: the thesis' pulse run under a PID or a FOPID, in about a second.

Only python-control and the cart-pole modules the run needs are imported, when it runs.
"""

from __future__ import annotations

import math

from .output import BadInputError, _format_value, _print_json

__all__ = ["add_command"]


def _number(args, name: str) -> float | None:
    """The number given to ``--name``, or ``None`` if the option was left out."""
    text = getattr(args, name.replace("-", "_"))
    if text is None:
        return None
    try:
        value = float(text)
    except ValueError:
        raise BadInputError(f"cartpole --{name}: {text!r} is not a number") from None
    if not math.isfinite(value):
        raise BadInputError(f"cartpole --{name}: must be a finite number, got {text!r}")
    return value


def _cartpole_controller(values: dict, method: str = "direct"):
    """The angle controller the options ask for: the integer PID, or a FOPID."""
    from ..cartpole.angle_loop import angle_pid
    from ..fractional.fopid import FOPID

    if values["lam"] == 1 and values["mu"] == 1 and method == "direct":
        return angle_pid(values["kp"], values["ki"], values["kd"], values["filter"])
    if values["filter"] is not None:
        raise ValueError("--filter applies to the integer PID only (--lam 1 --mu 1, direct)")
    return FOPID(values["kp"], values["ki"], values["kd"], values["lam"], values["mu"])


def _cartpole_summary(controller, values: dict, args) -> dict:
    """Run the pulse; the integer PID by the exact continuous route, a FOPID directly."""
    import numpy as np

    from ..cartpole.angle_loop import disturbance_rejection, run_parameters
    from ..cartpole.fopid_loop import fopid_rejection
    from ..fractional.fopid import FOPID
    from ..metrics import integral_criteria, rise_time

    params = run_parameters(values["gravity"], values["t-final"], values["time-step"])
    timing = {"t_final": values["t-final"], "time_step": values["time-step"]}
    if isinstance(controller, FOPID):
        summary = fopid_rejection(
            controller, params, method=args.method, nonlinear=args.nonlinear, **timing
        ).to_dict()
    else:
        result = disturbance_rejection(controller, params, nonlinear=args.nonlinear, **timing)
        summary = result.to_dict()
        t, theta = result.response.time, result.response.outputs[2]
        with np.errstate(over="ignore", invalid="ignore"):  # an unstable run may overflow
            summary.update(integral_criteria(t, -theta) if np.all(np.isfinite(theta)) else {})
            summary["rise_time"] = rise_time(t, theta)
        summary["stability_method"] = "closed-loop poles"
        summary["method"] = "exact"
    for key in ("iae", "ise", "itae", "rise_time"):  # not finite: not a number to print
        value = summary.get(key)
        summary[key] = value if value is not None and math.isfinite(value) else None
    return summary


def _cartpole(args) -> int:
    names = ("kp", "ki", "kd", "filter", "gravity", "lam", "mu", "t-final", "time-step")
    values = {name: _number(args, name) for name in names}
    try:
        controller = _cartpole_controller(values, args.method)
        summary = _cartpole_summary(controller, values, args)
    except ValueError as error:
        message = str(error)
        for name, flag in (("t_final", "--t-final"), ("time_step", "--time-step")):
            message = message.replace(name, flag)
        raise BadInputError(f"cartpole: {message}") from None
    summary["gains"] = {"kp": values["kp"], "ki": values["ki"], "kd": values["kd"]}
    summary["orders"] = {"lam": values["lam"], "mu": values["mu"]}
    summary["filter"] = values["filter"]
    if args.json:
        _print_json(summary)
        return 0
    derivative = (
        "ideal derivative"
        if values["filter"] is None
        else f"filter N = {values['filter']:g} rad/s"
    )
    if summary["closed_loop_poles"] is None or values["lam"] != 1 or values["mu"] != 1:
        derivative = f"lambda = {values['lam']:g}, mu = {values['mu']:g}, {args.method} solver"
    print(
        f"cart-pole angle loop: {summary['controller']} kp = {values['kp']:g} N/rad, "
        f"ki = {values['ki']:g} N/(rad s), kd = {values['kd']:g} N s/rad, {derivative}"
    )
    model = "nonlinear plant" if args.nonlinear else "linear model"
    print(
        f"  {model}, g = {summary['gravity']:g} m/s^2; 1000 N for 1 ms at t = 0 (1 N s); "
        f"{values['t-final']:g} s"
    )
    verdict = "stable" if summary["stable"] else "UNSTABLE"
    if summary["closed_loop_poles"] is None:
        method = summary["stability_method"]
        print(f"  closed-loop poles  none: fractional orders; {method}: {verdict}")
    else:
        # Conjugate pairs once, with ±; real poles without a zero imaginary part.
        pairs = [complex(re, im) for re, im in summary["closed_loop_poles"] if im >= -1e-12]
        poles = ", ".join(
            f"{p.real:.4f} ± {p.imag:.4f}j" if p.imag > 1e-12 else f"{p.real:.4f}" for p in pairs
        )
        print(f"  closed-loop poles  {poles} rad/s: {verdict}")
    print(
        f"  peak angle         {_format_value(summary['peak'], 'rad')} at "
        f"{_format_value(summary['t_peak'], 's', 3)}"
    )
    print(f"  undershoot         {_format_value(summary['undershoot'], 'rad')}")
    settling = summary["settling_time"]
    if settling is not None:
        settling_text = f"{settling:.3f} s (2 % of the largest |theta|)"
    elif not summary["stable"]:
        settling_text = "none: the loop is unstable"
    else:
        settling_text = f"not settled within {summary['t_final']:g} s"
    print(f"  settling time      {settling_text}")
    print(f"  peak force         {_format_value(summary['peak_force'], 'N', 2)}")
    print(
        f"  cart velocity      {_format_value(summary['cart_velocity'], 'm/s')} at the end "
        f"(largest |x| {_format_value(summary['cart_excursion'], 'm', 3)})"
    )
    rise = _format_value(summary["rise_time"], "s", 4)
    print(f"  rise time          {rise} (10-90 % of |theta| to its first peak)")
    units = {"iae": "rad s", "ise": "rad^2 s", "itae": "rad s^2"}
    criteria = [
        "n/a" if summary[k] is None else f"{summary[k]:.4e} {unit}" for k, unit in units.items()
    ]
    print(f"  IAE, ISE, ITAE     {', '.join(criteria)}")
    if summary["diverged"]:
        print(
            f"  the response overflowed: the numbers are those up to t = "
            f"{summary['t_final']:.3f} s"
        )
    return 0


def add_command(commands, json_help: str) -> None:
    """Register ``cartpole``.

    Parameters
    ----------
    commands : argparse._SubParsersAction
        The top-level parser's subcommands.
    json_help : str
        The help text of every ``--json`` flag.
    """
    cartpole = commands.add_parser(
        "cartpole",
        help="the cart-pole's angle loop under a PID, hit by a 1 N s pulse",
        description="The thesis' disturbance-rejection set-up: the cart-pole (thesis "
        "parameters) regulated to theta = 0 by a PID acting on -theta, with 1000 N for 1 ms "
        "added to the control force at t = 0. Prints the closed-loop poles, the peak angle, "
        "the settling time, the peak force and the cart's final velocity. An unstable "
        "controller still exits 0, with stable: false.",
    )
    numbers = (
        ("--kp", "KP", True, None, "proportional gain (N/rad)"),
        ("--ki", "KI", True, None, "integral gain (N/(rad s))"),
        ("--kd", "KD", True, None, "derivative gain (N s/rad)"),
        (
            "--filter",
            "N",
            False,
            None,
            "derivative filter kd N s/(s + N), N > 0 in rad/s (default: an ideal derivative)",
        ),
        ("--lam", "LAMBDA", False, "1", "order of the integral, ki s^-lambda (default 1)"),
        ("--mu", "MU", False, "1", "order of the derivative, kd s^mu (default 1)"),
        ("--gravity", "G", False, "9.81", "gravitational acceleration (m/s^2, default 9.81)"),
        ("--t-final", "T", False, "5", "simulated time (s, default 5)"),
        (
            "--time-step",
            "DT",
            False,
            "0.001",
            "spacing of the samples (s, at most the 1 ms pulse; default 0.001)",
        ),
    )
    for flag, metavar, required, default, text in numbers:
        # Read as text and checked by the command, so that a bad number is one error line.
        cartpole.add_argument(flag, metavar=metavar, required=required, default=default, help=text)
    cartpole.add_argument(
        "--nonlinear",
        action="store_true",
        help="simulate the nonlinear plant (the poles are then its linearization's)",
    )
    cartpole.add_argument(
        "--method",
        choices=("direct", "discrete", "exact", "oustaloup"),
        default="direct",
        help="for fractional orders: 'direct' solves the loop in the time domain by product "
        "integration (default; the only one with --nonlinear); 'discrete' runs the sampled "
        "Grunwald-Letnikov controller; 'exact' inverts the linear loop's Laplace transforms; "
        "'oustaloup' replaces each fractional power by an Oustaloup filter (N = 5, "
        "1e-3 to 1e3 rad/s)",
    )
    cartpole.add_argument("--json", action="store_true", help=json_help)
    cartpole.set_defaults(handler=_cartpole)
