"""Tables of the servo identification, step by step, each step named by its command.

The chapters show what :func:`~pendulab.servo_pendulum.identify_servo` fitted on
every step. Each table has one entry per step, in the order of the identification,
named by :func:`~pendulab.servo_pendulum.step_labels.step_label` of its amplitude.
"""

from __future__ import annotations

import pandas as pd

from ..display import complex_number, number
from ..second_order import CRITICAL_SETTLING_CONSTANT
from .identification import ServoIdentification
from .step_labels import step_label

__all__ = ["dead_time_table", "free_fit_table", "critical_fit_table", "settling_hypothesis_table"]


def dead_time_table(servo: ServoIdentification, space: str = "\u00a0") -> pd.DataFrame:
    """The fitted dead time of every servo step, in ms.

    Parameters
    ----------
    servo : ServoIdentification
        The fitted servo steps.
    space : str, default no-break space
        The space in the step labels (see
        :func:`~pendulab.servo_pendulum.step_labels.step_label`).

    Returns
    -------
    pandas.DataFrame
        Column ``dead time (ms)``: the critically damped fit's dead time of
        each step (ms, unrounded), indexed by the step's label.
    """
    return pd.DataFrame(
        {"dead time (ms)": [1000 * s.critical.delay for s in servo.steps]},
        index=[step_label(s.step.amplitude, space) for s in servo.steps],
    )


def _labels(servo: ServoIdentification) -> list[str]:
    return [step_label(s.step.amplitude) for s in servo.steps]


def free_fit_table(servo: ServoIdentification) -> pd.DataFrame:
    """The free two-pole fit (no dead time) and the settling-time rule, one column per step.

    Parameters
    ----------
    servo : ServoIdentification
        The fitted servo steps.

    Returns
    -------
    pandas.DataFrame
        Rows: the free fit's poles (rad/s, 2 decimals, as a conjugate pair) and
        overshoot (%, 1), the 2 % settling time from the step (s, 2) and the
        rule's pole ``-4/t_s`` (rad/s, 2), as text; columns named by the steps.
    """
    steps = servo.steps
    return pd.DataFrame(
        {
            "free fit: poles p₁,₂ (rad/s)": [
                complex_number(s.free.poles[0], 2, pair=True) for s in steps
            ],
            "free fit: overshoot (%)": [number(s.free.overshoot, 1) for s in steps],
            "2 % settling time tₛ from the step (s)": [
                number(s.settling.settling_time, 2) for s in steps
            ],
            "report's rule −4/tₛ (rad/s)": [number(s.settling.pole, 2) for s in steps],
        },
        index=_labels(servo),
    ).T


def critical_fit_table(servo: ServoIdentification) -> pd.DataFrame:
    """The critically damped fit with dead time, one column per step.

    Parameters
    ----------
    servo : ServoIdentification
        The fitted servo steps.

    Returns
    -------
    pandas.DataFrame
        Rows: the double pole ``p`` (rad/s, 2 decimals), ``gamma`` (1/s², 1),
        the DC gain ``gamma/p²`` (4) and the dead time (ms, 1), as text;
        columns named by the steps.
    """
    steps = servo.steps
    return pd.DataFrame(
        {
            "double pole p (rad/s)": [number(s.critical.pole, 2) for s in steps],
            "γ (1/s²)": [number(s.critical.gain, 1) for s in steps],
            "DC gain γ/p²": [number(s.critical.dc_gain, 4) for s in steps],
            "dead time τ (ms)": [number(1000 * s.critical.delay, 1) for s in steps],
        },
        index=_labels(servo),
    ).T


def settling_hypothesis_table(hypothesis: pd.DataFrame) -> pd.DataFrame:
    """The settling-time hypothesis, one column per step and one for their mean.

    Parameters
    ----------
    hypothesis : pandas.DataFrame
        The output of
        :func:`~pendulab.servo_pendulum.identification.settling_time_hypothesis`
        (one row per step, all stepped at the same time).

    Returns
    -------
    pandas.DataFrame
        Rows: the settling time from ``t = 0`` (s, 3 decimals), the dead time
        (ms, 1), the net settling time after the step and the dead time (s,
        3), the poles that it gives through ``-4/t`` and through the double
        pole's exact constant (rad/s, 2) and the critically damped fit's pole
        (rad/s, 2), as text. Columns: the steps' labels and ``mean``.

    Raises
    ------
    ValueError
        If the steps were not all at the same time.
    """
    step_times = hypothesis["step_time"].unique()
    if len(step_times) != 1:
        raise ValueError(f"the steps are at different times: {sorted(step_times)} s")
    net = f"tₛ − {step_times[0]:g} s − τ"
    columns = {
        "settling_from_start": ("settling time from t = 0 (s)", 3),
        "delay": ("dead time τ (ms)", 1),
        "net_settling": (f"{net} (s)", 3),
        "rule_pole": (f"−4/({net}) (rad/s)", 2),
        "exact_pole": (f"−{CRITICAL_SETTLING_CONSTANT:.3f}/({net}) (rad/s)", 2),
        "fitted_pole": ("critically damped fit p (rad/s)", 2),
    }
    shown = hypothesis[list(columns)].set_axis([step_label(u) for u in hypothesis["u"]]).copy()
    shown["delay"] *= 1000
    shown.loc["mean"] = shown.mean()
    shown = shown.apply(lambda col: col.map(lambda v: number(v, columns[col.name][1])))
    shown.columns = [name for name, _ in columns.values()]
    return shown.T
