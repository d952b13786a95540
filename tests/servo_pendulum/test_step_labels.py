"""Labels of the rig's command steps (:mod:`pendulab.servo_pendulum.step_labels`).

The label is read from the recorded step's amplitude; the shipped file names spell the same
command independently (``servo_step_minus_pi_6``), so the two must agree on every recording.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

import pendulab
from pendulab import data
from pendulab.servo_pendulum.step_labels import step_label

STEP_FILES = sorted(pendulab.DATA_DIR.glob("*_step_*.csv"))


def _label_from_file_name(stem: str) -> str:
    """``plant_step_plus_pi_9`` -> ``u = +π/9``, from the name alone."""
    match = re.fullmatch(r"(?:servo|plant)_step_(plus|minus)_pi_(\d+)", stem)
    assert match, stem
    return f"u = {'+' if match[1] == 'plus' else '−'}π/{match[2]}"


def test_there_are_step_recordings():
    assert len(STEP_FILES) == 8


@pytest.mark.parametrize("path", STEP_FILES, ids=lambda p: p.stem)
def test_the_label_of_the_recorded_step_is_the_file_names(path):
    recording = data.load_recording(path)
    step = data.find_step(recording, "u")
    assert step_label(step.amplitude, space=" ") == _label_from_file_name(path.stem)


def test_the_default_space_does_not_break():
    assert step_label(np.pi / 6) == "u\u00a0=\u00a0+π/6"
    assert step_label(-np.pi / 9) == "u\u00a0=\u00a0−π/9"


def test_a_step_near_a_fraction_is_named_by_it_and_others_in_radians():
    # Within 0.1 % of pi/6 it is pi/6; 1 % off it is a number, with a Unicode minus.
    assert step_label(-1.0009 * np.pi / 6, space=" ") == "u = −π/6"
    assert step_label(1.01 * np.pi / 6, space=" ") == "u = 0.529 rad"
    assert step_label(-0.3, space=" ") == "u = −0.300 rad"


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_a_step_that_is_not_a_number_is_refused(bad):
    with pytest.raises(ValueError, match="finite"):
        step_label(bad)
