"""Speed of the nonlinear free-swing fit on a 5 s, 1 kHz recording (a script, not a test).

Run from the repository root::

    python benchmarks/free_swing.py [--repeat 5]

Tables:

1. :func:`pendulab.identification.free_swing.fit_free_swing` (``friction="auto"``) on 5 s at
   1 kHz read by a 0.09-degree encoder, starting mid-swing, for releases of 20 to 160 degrees
   and each friction law: the minimum and median of ``--repeat`` timed runs after one untimed
   warm-up (the machine is shared: the minimum is the cost, the median the weather), the model
   evaluations and the error of ``omega_n``;
2. one evaluation of the model with its Jacobian: pendulab's RK4 with exact reversals
   (:func:`pendulab.identification.swing_model.swing_trajectory`) against
   :func:`scipy.integrate.odeint` and :func:`scipy.integrate.solve_ivp` on the same 16
   variational states (with a smoothed sign, as they cannot stop at a reversal);
3. a fresh interpreter that imports pendulab, reads the recording from a CSV file and fits it:
   the start-up included, as ``identify pendulum`` will pay it.
"""

from __future__ import annotations

import argparse
import math
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from scipy.integrate import odeint, solve_ivp

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from pendulab.identification.free_swing import fit_free_swing  # noqa: E402
from pendulab.identification.swing_model import swing_trajectory  # noqa: E402
from pendulab.sensors import Encoder  # noqa: E402
from pendulab.servo_pendulum.experiments import Experiment, simulate_experiment  # noqa: E402
from pendulab.servo_pendulum.truth import PendulumTruth, TruthModel  # noqa: E402

LAWS = {
    "viscous": PendulumTruth(9.4, 0.01, 0.0, 0.0),
    "coulomb": PendulumTruth(9.4, 0.0, 0.0, 0.4),
    "quadratic": PendulumTruth(9.4, 0.0, 0.02, 0.0),
    "viscous+coulomb": PendulumTruth(10.9, 0.004, 0.0, 0.35),
}
RELEASES = (20.0, 60.0, 100.0, 150.0, 160.0)


def recording(pendulum: PendulumTruth, degrees: float) -> tuple[np.ndarray, np.ndarray]:
    """5 s at 1 kHz from a 0.09-degree encoder, starting 0.37 s after the release."""
    truth = TruthModel(
        pendulum=pendulum, sample_time=1e-3, encoder=Encoder(np.deg2rad(0.09), zero_angle=-0.05)
    )
    experiment = Experiment(
        "swing", "pendulum", 5.0, initial_angle=np.deg2rad(degrees), recording_start=0.37
    )
    frame = simulate_experiment(truth, experiment)
    return frame["t"].to_numpy(), frame["theta"].to_numpy()


def timed(function, repeat: int) -> tuple[float, float, object]:
    """Minimum and median seconds of ``repeat`` runs after a warm-up, and the last result."""
    result = function()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return min(times), statistics.median(times), result


def fit_table(repeat: int) -> list[str]:
    rows = ["| law | release (deg) | chosen | min (s) | median (s) | evaluations | ωn error |"]
    rows.append("|---|---|---|---|---|---|---|")
    for law, pendulum in LAWS.items():
        for degrees in RELEASES:
            t, theta = recording(pendulum, degrees)
            best, median, fit = timed(lambda t=t, theta=theta: fit_free_swing(t, theta), repeat)
            error = fit.natural_frequency / pendulum.natural_frequency - 1
            rows.append(
                f"| {law} | {degrees:.0f} | {'+'.join(fit.friction_terms) or 'none'} "
                f"| {best:.3f} | {median:.3f} | {fit.evaluations} | {error:+.1e} |"
            )
    return rows


def _variational(p, scale):
    """The 16 variational states with a smoothed sign, for odeint and solve_ivp."""
    wn, zeta, c, mu, th0 = p[:5]
    w2, b, k = wn * wn, 2 * zeta * wn, mu / scale

    def rhs(x, _t):
        th, w = x[0], x[1]
        s, v = x[2:9], x[9:16]
        sn, cs, sg = math.sin(th - th0), math.cos(th - th0), math.tanh(w / scale)
        a, d = -w2 * cs, -b - 2 * c * abs(w) - k * (1 - sg * sg)
        forcing = (-2 * wn * sn - 2 * zeta * w, -2 * wn * w, -abs(w) * w, -sg, w2 * cs, 0, 0)
        return [w, -w2 * sn - b * w - c * abs(w) * w - mu * sg, *v] + [
            a * s[i] + d * v[i] + forcing[i] for i in range(7)
        ]

    return rhs


def evaluation_table(repeat: int) -> list[str]:
    p = np.array([9.4, 0.005, 0.02, 0.3, 0.0, np.deg2rad(150.0), 0.0])
    t = np.arange(0.0, 5.0, 0.01)
    step = 2 * np.pi / 9.4 / 64
    rhs = _variational(p, 1e-3 * 2 * 9.4)
    x0 = np.zeros(16)
    x0[0], x0[7] = p[5], 1.0
    runs = {
        "pendulab RK4, exact reversals (swing_trajectory)": lambda: swing_trajectory(p, t, step),
        "scipy odeint (LSODA), rtol 1e-8": lambda: odeint(rhs, x0, t, rtol=1e-8, atol=1e-10),
        "scipy solve_ivp (DOP853), rtol 1e-8": lambda: solve_ivp(
            lambda tt, x: rhs(x, tt), (0, t[-1]), x0, t_eval=t, method="DOP853", rtol=1e-8
        ),
    }
    rows = ["| one evaluation with its Jacobian (5 s, 150 deg) | min (ms) | median (ms) |"]
    rows.append("|---|---|---|")
    for name, run in runs.items():
        best, median, _ = timed(run, repeat)
        rows.append(f"| {name} | {best * 1e3:.1f} | {median * 1e3:.1f} |")
    return rows


def startup_table(repeat: int) -> list[str]:
    t, theta = recording(LAWS["viscous+coulomb"], 150.0)
    script = (
        "import sys, pandas as pd\n"
        "from pendulab.identification.free_swing import fit_free_swing\n"
        "frame = pd.read_csv(sys.argv[1])\n"
        "fit = fit_free_swing(frame['t'].to_numpy(), frame['theta'].to_numpy())\n"
        "print(fit.natural_frequency)\n"
    )
    rows = ["| fresh interpreter: import, read the CSV, fit | min (s) | median (s) |"]
    rows.append("|---|---|---|")
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "swing.csv"
        np.savetxt(path, np.column_stack([t, theta]), delimiter=",", header="t,theta", comments="")
        command = [sys.executable, "-c", script, str(path)]
        best, median, _ = timed(
            lambda: subprocess.run(command, check=True, capture_output=True, cwd=ROOT), repeat
        )
    rows.append(
        f"| 5 s at 1 kHz, 150 degrees, viscous + dry friction | {best:.2f} | {median:.2f} |"
    )
    return rows


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="timed runs per row")
    args = parser.parse_args(argv)
    for table in (fit_table, evaluation_table, startup_table):
        print("\n".join(table(args.repeat)), end="\n\n", flush=True)


if __name__ == "__main__":
    main()
