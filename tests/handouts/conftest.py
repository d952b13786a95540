"""Fixtures of the handouts' tests; the synthetic book is built by :mod:`handout_book`."""

from __future__ import annotations

from pathlib import Path

import pytest
from handout_book import write_book


@pytest.fixture
def book(tmp_path) -> Path:
    """The synthetic book's root."""
    return write_book(tmp_path / "book")
