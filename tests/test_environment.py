"""The environment report: versions from the metadata, the machine from the system.

Each value is checked against another route to the same fact: a module's
own ``__version__``, ``sys.version_info``, ``/proc`` on Linux.
"""

from __future__ import annotations

import os
import platform
import sys
from pathlib import Path

import numpy
import pandas
import pytest
import scipy

import pendulab
from pendulab import environment


def test_versions_are_those_the_modules_report():
    frame = environment.versions()
    assert list(frame.columns) == ["package", "version", "role"]
    assert list(frame["package"]) == list(environment.PACKAGES)
    version = dict(zip(frame["package"], frame["version"], strict=True))
    assert version["numpy"] == numpy.__version__
    assert version["scipy"] == scipy.__version__
    assert version["pandas"] == pandas.__version__
    assert version["pendulab"] == pendulab.__version__
    assert version["python"] == "{}.{}.{}".format(*sys.version_info[:3])
    assert all(frame["role"].str.len() > 0)


def test_versions_of_a_list_and_of_a_missing_package():
    frame = environment.versions(["python", "no-such-distribution-pendulab"])
    assert list(frame["version"])[1] == "not installed"
    assert list(frame["role"]) == ["", ""]


def test_every_pinned_package_of_the_table_is_pinned_in_the_lock_file():
    lock = (Path(__file__).resolve().parent.parent / "requirements.lock").read_text().lower()
    pins = dict(line.split("==", 1) for line in lock.splitlines() if "==" in line)
    pins = {name.replace("_", "-"): version.strip() for name, version in pins.items()}
    frame = environment.versions()
    for name, version in zip(frame["package"], frame["version"], strict=True):
        if name in ("python", "pendulab"):
            continue
        assert pins.get(name.lower()) == version, f"{name}: {version} is not the pinned one"


def test_machine():
    info = environment.machine()
    assert info["logical cores"] == os.cpu_count()
    assert 1 <= info["cores available"] <= info["logical cores"]
    assert info["operating system"].startswith(platform.system())
    assert info["processor"]


@pytest.mark.skipif(not Path("/proc/meminfo").is_file(), reason="Linux only")
def test_memory_and_processor_agree_with_proc():
    info = environment.machine()
    meminfo = Path("/proc/meminfo").read_text()
    total = next(line for line in meminfo.splitlines() if line.startswith("MemTotal"))
    kib = int(total.split()[1])
    # Measured: pages x page size equals MemTotal exactly here (glibc reads it from there);
    # the only difference left is the rounding to 0.1 GiB, at most 0.05 GiB.
    assert info["memory (GiB)"] == pytest.approx(kib / 2**20, abs=0.05 + 1e-9)
    cpuinfo = Path("/proc/cpuinfo").read_text()
    if "model name" in cpuinfo:
        assert info["processor"] in " ".join(cpuinfo.split())
