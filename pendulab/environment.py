"""The environment a computation ran in: the versions of the packages, and the machine.

For the book's reproducibility appendix: :func:`versions` reads each
installed distribution's version from its metadata, :func:`machine` the
operating system, the processor, the number of cores and the memory.
Nothing here is cached: each call reads the running environment.
"""

from __future__ import annotations

import os
import platform
import re
import subprocess
from importlib import metadata
from pathlib import Path

import pandas as pd

__all__ = ["PACKAGES", "versions", "machine"]

#: The distributions the book depends on, and what each one does for it.
PACKAGES = {
    "python": "the interpreter",
    "pendulab": "this book's package",
    "numpy": "arrays and linear algebra",
    "scipy": "integration, optimization, special functions",
    "control": "transfer functions, state space, responses (python-control)",
    "sympy": "symbolic derivations",
    "pandas": "tables",
    "matplotlib": "figures",
    "jupyter-book": "builds the book",
    "sphinx": "the documentation engine under Jupyter Book",
    "myst-nb": "executes the notebooks and renders their outputs",
    "myst-parser": "the MyST markdown of the pages",
    "sphinx-book-theme": "the HTML theme",
    "sphinx-exercise": "the exercises and their solutions",
    "sphinxcontrib-bibtex": "the citations and the bibliography",
    "nbclient": "runs a notebook's kernel",
    "ipykernel": "the notebooks' Python kernel",
    "nbval": "checks the stored outputs of the notebooks (make test)",
    "pytest": "the unit tests",
    "ruff": "lint and format",
}


def versions(packages: dict[str, str] | list[str] | None = None) -> pd.DataFrame:
    """The installed version of each package, as its distribution's metadata gives it.

    Parameters
    ----------
    packages : dict or list of str, optional
        Distribution names (``"myst-nb"``, ``"control"``), or a dict of
        names and what each is for; ``"python"`` is the interpreter. Default
        :data:`PACKAGES`.

    Returns
    -------
    pandas.DataFrame
        Columns: package, version (``"not installed"`` if it is not), and
        role (what it is for; empty for a list).
    """
    packages = PACKAGES if packages is None else packages
    roles = packages if isinstance(packages, dict) else dict.fromkeys(packages, "")
    records = []
    for name, role in roles.items():
        if name == "python":
            version = platform.python_version()
        else:
            try:
                version = metadata.version(name)
            except metadata.PackageNotFoundError:
                version = "not installed"
        records.append({"package": name, "version": version, "role": role})
    return pd.DataFrame.from_records(records, columns=["package", "version", "role"])


def _processor() -> str:
    """The processor's model name: /proc/cpuinfo on Linux, sysctl on macOS, else platform's."""
    cpuinfo = Path("/proc/cpuinfo")
    if cpuinfo.is_file():
        match = re.search(r"^model name\s*:\s*(.+)$", cpuinfo.read_text(), re.MULTILINE)
        if match:
            return re.sub(r"\s+", " ", match.group(1)).strip()
    if platform.system() == "Darwin":
        try:
            found = subprocess.run(
                ["sysctl", "-n", "machdep.cpu.brand_string"],
                capture_output=True,
                text=True,
                timeout=5,
                check=True,
            )
            return found.stdout.strip()
        except (OSError, subprocess.SubprocessError):
            pass
    return platform.processor() or platform.machine() or "unknown"


def _memory_bytes() -> int | None:
    """The physical memory, in bytes, or None where the system does not say."""
    try:
        return int(os.sysconf("SC_PAGE_SIZE")) * int(os.sysconf("SC_PHYS_PAGES"))
    except (AttributeError, ValueError, OSError):
        return None


def machine() -> dict[str, str | int | float]:
    """The machine: operating system, processor, cores and memory.

    Returns
    -------
    dict
        ``"operating system"`` (system, release and machine type, e.g.
        ``"Linux 6.1.0 (x86_64)"``), ``"processor"`` (its model name),
        ``"logical cores"`` (int, :func:`os.cpu_count`), ``"cores available"``
        (int: those this process may run on) and ``"memory (GiB)"`` (float,
        physical memory, one decimal; absent where the system does not say).
    """
    cores = os.cpu_count() or 1
    try:
        available = len(os.sched_getaffinity(0))
    except AttributeError:  # not on macOS or Windows
        available = cores
    info: dict[str, str | int | float] = {
        "operating system": f"{platform.system()} {platform.release()} ({platform.machine()})",
        "processor": _processor(),
        "logical cores": cores,
        "cores available": available,
    }
    memory = _memory_bytes()
    if memory is not None:
        info["memory (GiB)"] = round(memory / 2**30, 1)
    return info
