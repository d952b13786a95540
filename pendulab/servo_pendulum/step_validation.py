"""Each step recording beside the models that should reproduce it (report Figs. 5 and 7, Table 1).

The servo's steps (§2.3.2, Fig. 5) and the full plant's (§2.4.4, Fig. 7) are
compared with our model and with the report's, which is delayed by the dead
time the report designs for. Panels are dictionaries for
:func:`pendulab.plotting.plot_response_grid`; Table 1 is the error of each model
over a window after each step (:func:`pendulab.metrics.percent_error`).
"""

from __future__ import annotations

from pathlib import Path

import control as ct
import pandas as pd

from ..delay import delayed_step_response
from ..metrics import percent_error
from .identification import ServoIdentification
from .plant_gain import PlantIdentification
from .step_labels import step_label

__all__ = ["servo_step_panels", "plant_step_panels", "table1"]


def servo_step_panels(
    servo: ServoIdentification, recordings: list, report_model: ct.LTI, xlim=(0.8, 2.5)
) -> list[dict]:
    """One panel per servo step: the recording, the averaged model and the report's (Fig. 5).

    Parameters
    ----------
    servo : ServoIdentification
        The fitted steps; the averaged model is delayed by each step's own
        dead time.
    recordings : list of Recording
        The servo recordings (``t, u, phi``) that ``servo`` was fitted on, in
        the same order.
    report_model : control.LTI
        The report's servo ``Phi(s)/U(s)``, drawn without dead time.
    xlim : tuple of float, default (0.8, 2.5)
        Time window of every panel (s).

    Returns
    -------
    list of dict
        Panels titled by the step's label, with series ``recording``,
        ``averaged model, this step's dead time`` and ``report's model (no
        dead time)`` (rad).

    Raises
    ------
    ValueError
        If there are not as many recordings as steps.
    """
    if len(recordings) != len(servo.steps):
        raise ValueError(f"{len(recordings)} recordings for {len(servo.steps)} servo steps")
    panels = []
    for recording, step in zip(recordings, servo.steps, strict=True):
        t, event = recording.t, step.step
        averaged = delayed_step_response(
            servo.model, t, event.time, event.amplitude, step.critical.delay
        )
        report = delayed_step_response(report_model, t, event.time, event.amplitude)
        series = {
            "recording": recording["phi"],
            "averaged model, this step's dead time": averaged,
            "report's model (no dead time)": report,
        }
        panels.append(
            {"title": step_label(event.amplitude), "t": t, "xlim": xlim, "series": series}
        )
    return panels


def _report_responses(plant: PlantIdentification, report_model, report_delay: float):
    return [
        delayed_step_response(report_model, s.t, s.step.time, s.step.amplitude, report_delay)
        for s in plant.steps
    ]


def plant_step_panels(
    plant: PlantIdentification, report_model: ct.LTI, report_delay: float, xlim=(0.5, 8.0)
) -> list[dict]:
    """Two panels per plant step: the responses, and each model minus the recording (Fig. 7).

    Parameters
    ----------
    plant : PlantIdentification
        The plant fit: our model is the common ``K`` with each step's dead time.
    report_model : control.LTI
        The report's ``G(s)``.
    report_delay : float
        Dead time of the report's model (s).
    xlim : tuple of float, default (0.5, 8.0)
        Time window of every panel (s).

    Returns
    -------
    list of dict
        For each step, a panel titled by its label with series ``recording``,
        ``our model`` and ``report's G, <delay> s dead time`` (rad), then one
        titled ``<label>: model − recording`` with the same series minus the
        recording (the recording's own is zero).
    """
    names = ["recording", "our model", f"report's G, {report_delay:g} s dead time"]
    panels = []
    for step, report in zip(
        plant.steps, _report_responses(plant, report_model, report_delay), strict=True
    ):
        label, measured = step_label(step.step.amplitude), step.measured
        curves = [measured, step.simulated(plant.plant_gain), report]
        for title, offset in ((label, 0.0), (f"{label}: model − recording", measured)):
            series = {name: curve - offset for name, curve in zip(names, curves, strict=True)}
            panels.append({"title": title, "t": step.t, "xlim": xlim, "series": series})
    return panels


def table1(
    plant: PlantIdentification, report_model: ct.LTI, report_delay: float, window: float = 5.0
) -> pd.DataFrame:
    """The report's Table 1 on our recordings: each model's error over ``window`` after each step.

    Parameters
    ----------
    plant : PlantIdentification
        The plant fit (our model: the common ``K``, each step's dead time).
    report_model : control.LTI
        The report's ``G(s)``.
    report_delay : float
        Dead time of the report's model (s).
    window : float, default 5.0
        Seconds from the step over which the errors are measured, ``> 0``.

    Returns
    -------
    pandas.DataFrame
        One row per step, indexed by the recording's stem. Columns ``step``
        (its label), ``our model (%)`` and ``report's G on our data (%)``:
        ``100 ||y - y_model|| / ||y||`` over the window (%).

    Raises
    ------
    ValueError
        If ``window`` is not positive.
    """
    if not window > 0:
        raise ValueError(f"the error window must be positive, got {window} s")
    rows = {}
    for step, report in zip(
        plant.steps, _report_responses(plant, report_model, report_delay), strict=True
    ):
        t, event = step.t, step.step
        inside = (t >= event.time) & (t < event.time + window)
        measured = step.measured[inside]
        rows[Path(step.source).stem] = {
            "step": step_label(event.amplitude),
            "our model (%)": percent_error(measured, step.simulated(plant.plant_gain)[inside]),
            "report's G on our data (%)": percent_error(measured, report[inside]),
        }
    return pd.DataFrame.from_dict(rows, orient="index")
