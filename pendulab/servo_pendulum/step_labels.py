"""How the book names the rig's command steps in tables and panel titles: ``u = +π/6``.

The lab report's servo and plant experiments step the command by ``±π/6`` and
``±π/9`` rad. A label names the step by that fraction, read from the step's
amplitude (the recording), not from the file name; any other amplitude is
written in radians.
"""

from __future__ import annotations

import numpy as np

from ..display import number

__all__ = ["STEP_COMMANDS", "step_label"]

#: The report's step commands: name in the label -> magnitude (rad).
STEP_COMMANDS = {"π/6": np.pi / 6, "π/9": np.pi / 9}


def step_label(amplitude: float, space: str = "\u00a0") -> str:
    """The label of a command step, e.g. ``u = −π/6`` (Unicode minus).

    Parameters
    ----------
    amplitude : float
        The step of the command ``u`` (rad). Within 0.1 % of one of
        :data:`STEP_COMMANDS` it is named by that fraction.
    space : str, default no-break space
        The space around ``=`` (and before ``rad``): a no-break space keeps
        the label on one line in a table's index; ``" "`` for a plain one.

    Returns
    -------
    str
        ``u = ±π/6`` or ``u = ±π/9``; otherwise ``u = −0.300 rad``.

    Raises
    ------
    ValueError
        If ``amplitude`` is not a finite number.
    """
    amplitude = float(amplitude)
    if not np.isfinite(amplitude):
        raise ValueError(f"step amplitude must be a finite number of rad, got {amplitude}")
    for name, value in STEP_COMMANDS.items():
        if np.isclose(abs(amplitude), value, rtol=1e-3, atol=0.0):
            return f"u{space}={space}{'+' if amplitude > 0 else '−'}{name}"
    return f"u{space}={space}{number(amplitude, 3)}{space}rad"
