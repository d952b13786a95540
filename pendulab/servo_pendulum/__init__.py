"""The servo-pendulum of the lab report: models, truth model, experiments and identification.

* :mod:`~pendulab.servo_pendulum.models`: the linear models and the rig's limits;
* :mod:`~pendulab.servo_pendulum.derivation`: the sympy linearization of §2.2;
* :mod:`~pendulab.servo_pendulum.truth`: the nonlinear truth behind ``data/``;
* :mod:`~pendulab.servo_pendulum.experiments`: the recordings synthesized on it;
* :mod:`~pendulab.servo_pendulum.identification`: pendulum, servo, and the
  whole chain on a folder of recordings;
* :mod:`~pendulab.servo_pendulum.plant_gain`: the gain ``K`` of the full plant.
"""

from . import derivation, experiments, identification, models, plant_gain, truth
from .identification import (
    PendulumIdentification,
    PlantIdentification,
    RigIdentification,
    ServoIdentification,
    identify_pendulum,
    identify_plant,
    identify_rig,
    identify_servo,
)
from .models import (
    COMMAND_LIMIT,
    critically_damped_servo_tf,
    full_plant_ss,
    full_plant_tf,
    pendulum_tf,
    servo_tf,
)

__all__ = [
    "derivation",
    "experiments",
    "identification",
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
