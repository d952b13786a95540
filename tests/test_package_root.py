"""The package root: its version and where it finds the shipped recordings."""

from __future__ import annotations

import re

import pytest

import pendulab


def test_version_is_a_release_number():
    assert re.fullmatch(r"\d+\.\d+\.\d+", pendulab.__version__)


def test_data_path_points_into_the_checkout():
    path = pendulab.data_path("pendulum_free_response.csv")
    assert path.parent == pendulab.DATA_DIR and path.is_file()


def test_data_path_says_where_data_is_expected(monkeypatch, tmp_path):
    """Installed without the repository, data/ is missing: say where it was looked for."""
    missing = tmp_path / "site-packages" / "data"
    monkeypatch.setattr(pendulab, "DATA_DIR", missing)
    with pytest.raises(FileNotFoundError) as error:
        pendulab.data_path("pendulum_free_response.csv")
    message = str(error.value)
    assert str(missing) in message and "\n" not in message
