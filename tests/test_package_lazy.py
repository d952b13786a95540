"""The system subpackages load their submodules on first use, and the CLI stays light.

``pendulab.cartpole`` and ``pendulab.servo_pendulum`` resolve their public names lazily
(PEP 562), so that importing one submodule, as the ``cartpole`` command does, does not import
sympy and the rest. Measured before the change: ``python -m pendulab cartpole ...`` imported
sympy, pandas and the servo identification, 0.7 s of its 2.7 s; without them the command costs
little more than ``import control``.
"""

from __future__ import annotations

import importlib
import json
import subprocess
import sys

import pytest

PACKAGES = ["pendulab.cartpole", "pendulab.servo_pendulum"]


@pytest.mark.parametrize("name", PACKAGES)
def test_every_public_name_resolves_and_is_listed(name):
    package = importlib.import_module(name)
    for public in package.__all__:
        value = getattr(package, public)
        if hasattr(value, "__module__") and not isinstance(value, type(package)):
            # a function or class is the one its own submodule defines
            assert getattr(importlib.import_module(value.__module__), public) is value
    assert set(package.__all__) <= set(dir(package))
    with pytest.raises(AttributeError, match="no attribute 'not_a_name'"):
        package.not_a_name  # noqa: B018


def _modules_after(code: str) -> set[str]:
    script = f"{code}\nimport json, sys\nprint(json.dumps(sorted(sys.modules)))"
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    return set(json.loads(run.stdout.splitlines()[-1]))


def test_the_cartpole_command_imports_neither_sympy_nor_pandas_nor_the_servo():
    code = (
        "import contextlib, io\nfrom pendulab.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        "    main(['cartpole', '--kp', '150', '--ki', '260', '--kd', '21', '--lam', '0.35',"
        " '--mu', '1.1', '--json'])"
    )
    loaded = _modules_after(code)
    assert "pendulab.cartpole.fopid_loop" in loaded  # the run happened
    assert not {"sympy", "pandas", "pendulab.servo_pendulum", "pendulab.data"} & loaded


def test_a_submodule_does_not_import_its_siblings():
    loaded = _modules_after("import pendulab.cartpole.angle_loop")
    assert "pendulab.cartpole.derivation" not in loaded and "sympy" not in loaded
