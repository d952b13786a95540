"""pendulab: re-deriving and re-computing a servo-pendulum lab report and a cart-pole thesis.

Modules, bottom layer first (imports point down only):

* :mod:`pendulab.data`: load and validate recordings;
* :mod:`pendulab.plants`, :mod:`pendulab.delay`, :mod:`pendulab.metrics`,
  :mod:`pendulab.published`, :mod:`pendulab.plotting`;
* :mod:`pendulab.identification`;
* :mod:`pendulab.synthesis` (the truth model behind ``data/``) and
  :mod:`pendulab.cli`.
"""

from pathlib import Path

__version__ = "0.1.0"

#: The reference recordings shipped with the book (``<repository>/data``).
DATA_DIR = Path(__file__).resolve().parent.parent / "data"


def data_path(name: str) -> Path:
    """Path of a shipped recording, e.g. ``data_path("pendulum_free_response.csv")``."""
    return DATA_DIR / name
