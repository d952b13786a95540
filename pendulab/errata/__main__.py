"""``python -m pendulab.errata [ROOT]``: write the errata page and the glossary of the book."""

from __future__ import annotations

import sys

from .pages import write_pages

if __name__ == "__main__":
    for path in write_pages(*sys.argv[1:2]):
        print(f"wrote {path}")
