"""ExoGuard from Python: the human and exoskeleton model, the walking task as a Gymnasium-style
environment, and trained walkers, on the same C++ code as the `exoguard` command line.

    import exoguard
    model = exoguard.Model(profile="older", exo="sagittal")
    model.describe()["human_mass_kg"]
    env = exoguard.envs.Walk(policy_dir="trained/walk")
    obs, info = env.reset(seed=1)

Bad input raises exoguard.InputError, a ValueError whose message is the command line's.
"""
import json

import numpy as np

from . import _exoguard
from ._exoguard import InputError
from . import envs
from .commands import stability, validate

__all__ = ["InputError", "Model", "Walker", "Device", "envs", "stability", "validate"]


class Model:
    """The 29-DoF person (kima) with the hip exoskeleton, as `exoguard model` builds it.

    profile: "paper" (the paper's ideal joint servos), "young" or "older" (human strength,
    activation and reflex delay; model/README.md). exo: "none", "sagittal" or "sagittal+frontal".
    """

    def __init__(self, profile="young", exo="none"):
        self._model = _exoguard.Model(profile, exo)
        self.profile = profile
        self.exo = exo

    def describe(self):
        """What `exoguard model --json` prints, as a dict (SI units; `parameters` by path)."""
        return json.loads(self._model.describe_json())


class Walker:
    """A trained walking policy (a folder with policy.exgp and train_config.toml), deterministic:
    act(observation) -> action, the mean of the policy the trainer learned."""

    def __init__(self, policy_dir):
        self._walker = _exoguard.Walker(str(policy_dir))

    def act(self, observation):
        return self._walker.act(np.asarray(observation, dtype=np.float64))

    @property
    def observation_size(self):
        return self._walker.observation_size

    @property
    def action_size(self):
        return self._walker.action_size

    @property
    def training_iteration(self):
        """PPO iterations done when the policy was written (-1 if the file does not say)."""
        return self._walker.training_iteration

    @property
    def human_profile(self):
        return self._walker.human_profile


class Device:
    """A trained recovery device (a folder with policy.exgp, device.toml and its predictor),
    deterministic: act(observation) -> hip torques before the device's clamp, the mean of the
    policy the trainer learned. Its observation is envs.Recovery's."""

    def __init__(self, device_dir):
        self._device = _exoguard.Device(str(device_dir))

    def act(self, observation):
        return self._device.act(np.asarray(observation, dtype=np.float64))

    @property
    def sensors(self):
        return self._device.sensors

    @property
    def actuation(self):
        return self._device.actuation

    @property
    def torque_limit_Nm(self):
        return self._device.torque_limit_Nm
