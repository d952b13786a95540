"""pendulab: re-deriving and re-computing a servo-pendulum lab report and a cart-pole thesis.

The package is layered; imports point down only (``tests/test_package_layering.py``
checks it):

1. generic building blocks: :mod:`~pendulab.data` (recordings),
   :mod:`~pendulab.signals`, :mod:`~pendulab.second_order`,
   :mod:`~pendulab.metrics`, :mod:`~pendulab.delay`,
   :mod:`~pendulab.controllers`, :mod:`~pendulab.sensors`,
   :mod:`~pendulab.plotting`, :mod:`~pendulab.notation`, :mod:`~pendulab.display`,
   :mod:`~pendulab.published`;
2. generic methods: :mod:`pendulab.identification`,
   :mod:`pendulab.simulation`, :mod:`pendulab.design` (root-locus PID design)
   and :mod:`pendulab.fractional` (fractional calculus and fractional-order systems);
3. one subpackage per physical system: :mod:`pendulab.servo_pendulum`
   (the lab report) and :mod:`pendulab.cartpole` (the thesis);
4. :mod:`pendulab.cli` on top.
"""

from pathlib import Path

__version__ = "0.1.0"

#: The reference recordings shipped with the book: ``<repository>/data`` in a source checkout.
DATA_DIR = Path(__file__).resolve().parent.parent / "data"


def data_path(name: str) -> Path:
    """Path of a shipped recording, e.g. ``data_path("pendulum_free_response.csv")``.

    Parameters
    ----------
    name : str
        File name inside ``data/``.

    Returns
    -------
    pathlib.Path
        ``DATA_DIR / name``; the file itself is not checked.

    Raises
    ------
    FileNotFoundError
        If the data folder is not where a source checkout has it (for
        example when the package was installed without the repository).
    """
    if not DATA_DIR.is_dir():
        raise FileNotFoundError(
            f"the recordings are expected in {DATA_DIR}, which does not exist; "
            "pendulab finds its data/ folder only when run from a clone of the repository "
            "(pip install -e .)"
        )
    return DATA_DIR / name
