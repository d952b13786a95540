"""The servo-pendulum of the lab report: models, truth model, experiments and identification.

* :mod:`~pendulab.servo_pendulum.models`: the linear models and the rig's limits;
* :mod:`~pendulab.servo_pendulum.derivation`: the sympy linearization of §2.2;
* :mod:`~pendulab.servo_pendulum.truth`: the nonlinear truth behind ``data/``;
* :mod:`~pendulab.servo_pendulum.experiments`: the recordings synthesized on it;
* :mod:`~pendulab.servo_pendulum.identification`: pendulum, servo, and the
  whole chain on a folder of recordings;
* :mod:`~pendulab.servo_pendulum.free_response`: the estimator valid for a free response;
* :mod:`~pendulab.servo_pendulum.large_swings`: the estimators from any release, with dry
  friction;
* :mod:`~pendulab.servo_pendulum.plant_gain`: the gain ``K`` of the full plant.
"""

from __future__ import annotations

from .._lazy import attach

# Submodules load on first use (PEP 562), so that importing one of them, as the command
# line does, does not import every other one and its dependencies (sympy, for one).
#: Where each public name lives: ``name -> submodule``.
_SOURCES = {
    "PendulumIdentification": "identification",
    "PlantIdentification": "identification",
    "RigIdentification": "identification",
    "ServoIdentification": "identification",
    "identify_pendulum": "identification",
    "identify_plant": "identification",
    "identify_rig": "identification",
    "identify_servo": "identification",
    "COMMAND_LIMIT": "models",
    "critically_damped_servo_tf": "models",
    "full_plant_ss": "models",
    "full_plant_tf": "models",
    "pendulum_tf": "models",
    "servo_tf": "models",
}
#: Submodules that are also public names of the package.
_SUBMODULES = (
    "derivation",
    "experiments",
    "free_response",
    "identification",
    "large_swings",
    "models",
    "plant_gain",
    "truth",
)

__all__ = [
    "derivation",
    "experiments",
    "free_response",
    "identification",
    "large_swings",
    "models",
    "plant_gain",
    "truth",
    "COMMAND_LIMIT",
    "pendulum_tf",
    "servo_tf",
    "critically_damped_servo_tf",
    "full_plant_tf",
    "full_plant_ss",
    "PendulumIdentification",
    "ServoIdentification",
    "PlantIdentification",
    "RigIdentification",
    "identify_pendulum",
    "identify_servo",
    "identify_plant",
    "identify_rig",
]


__getattr__, __dir__ = attach(__name__, _SOURCES, _SUBMODULES, __all__)
