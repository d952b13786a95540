"""``python -m pendulab``: see :mod:`pendulab.cli`."""

from .cli import main

raise SystemExit(main())
