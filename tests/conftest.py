"""pytest configuration for the pendulab unit tests: fixtures only.

The shared builders live in :mod:`helpers` (``tests/helpers.py``). The
names below are re-exported for the command-line tests, which import them
from here.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from helpers import (  # noqa: F401  (re-exported)
    NOISE_SD,
    csv_text,
    mentions_line,
    one_line,
    pendulum_recording,
    pendulum_truth,
    servo_recording,
    servo_truth,
)


@pytest.fixture
def make_csv(tmp_path):
    """Write ``text`` to ``tmp_path/name`` as given (bytes via UTF-8) and return the path."""

    def _make(name: str, text: str) -> Path:
        path = tmp_path / name
        path.write_bytes(text.encode("utf-8"))
        return path

    return _make
