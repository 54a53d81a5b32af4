"""Gymnasium-style environments of ExoGuard's tasks (no dependency on gymnasium itself):
reset(seed=...) -> (obs, info), step(action) -> (obs, reward, terminated, truncated, info), and
observation_space / action_space with shape, dtype and bounds. Observations, rewards and
terminations are the C++ trainer's (`exoguard train walk`), bit for bit."""
import numpy as np

from . import _exoguard


class Box:
    """A box space: arrays of `shape` with low <= x <= high (infinite bounds allowed)."""

    def __init__(self, low, high, shape, dtype=np.float64):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def sample(self, rng=None):
        """A point of the box; unbounded directions are drawn from a standard normal."""
        rng = rng if rng is not None else np.random.default_rng()
        finite = np.isfinite(self.low) & np.isfinite(self.high)
        x = rng.standard_normal(self.shape)
        x[finite] = rng.uniform(self.low[finite], self.high[finite])
        return x.astype(self.dtype)

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


def _episode_seed(seed):
    """An episode's seed: an integer >= 0, or a fresh one for None."""
    if seed is None:
        return int(np.random.default_rng().integers(0, 2**63))
    if not isinstance(seed, (int, np.integer)) or isinstance(seed, bool) or seed < 0:
        raise ValueError(f"seed = {seed!r}: expected an integer >= 0")
    return int(seed)


class Walk:
    """The walking task (tasks/walk/walk_task.h): the 53-D state 40 ms old, PD target offsets on
    the 23 actuated joints (and the reference clock's rate when the walker was trained with it),
    the imitation reward, pushes of [env], episodes of [env] episode_seconds.

    policy_dir: a trained walker's task (its train_config.toml, its [schedule] at the policy's
    iteration); config: a training config's [env]; neither: the default task. profile overrides
    the person. assist and push_scale set the training curriculum's level (assistant 0..1, pushes
    scaled 0..1); the defaults are the curriculum's end, the task the walker is deployed on.
    """

    def __init__(self, policy_dir=None, config=None, profile=None, assist=0.0, push_scale=1.0):
        self._env = _exoguard.WalkEnv(None if policy_dir is None else str(policy_dir),
                                      None if config is None else str(config), profile,
                                      float(assist), float(push_scale))
        self.observation_space = Box(-np.inf, np.inf, (self._env.observation_size,))
        # Actions arrive unclipped (a Gaussian sample), as in the trainer; the task clips them.
        self.action_space = Box(-np.inf, np.inf, (self._env.action_size,))
        self.step_seconds = self._env.step_seconds
        self.episode_seconds = self._env.episode_seconds
        self.human_profile = self._env.human_profile
        self._t = 0.0

    def reset(self, seed=None, options=None):
        """Starts an episode at a random phase of the clip (and its pushes) drawn from `seed`
        (an integer >= 0; None draws one). options={"pushes": [...]} replaces the drawn pushes by
        these, each a dict magnitude (N), direction (deg, 0 forward, +90 to the person's left),
        start (s from the episode's start) and duration (s)."""
        options = dict(options or {})
        pushes = options.pop("pushes", None)
        if options:
            raise ValueError(f"options: unknown keys {sorted(options)}; expected 'pushes'")
        seed = _episode_seed(seed)
        obs = self._env.reset(int(seed))
        if pushes is not None:
            keys = ("magnitude", "direction", "start", "duration")
            rows = []
            for p in pushes:
                if set(p) != set(keys):
                    raise ValueError(f"push {p!r}: expected the keys {', '.join(keys)}")
                rows.append([float(p[k]) for k in keys])
            self._env.set_pushes(rows)
        self._t = 0.0
        return obs, {"seed": int(seed), "time_s": 0.0}

    def step(self, action):
        obs, reward, terminated, truncated, terms = self._env.step(np.asarray(action, dtype=np.float64))
        self._t += self.step_seconds
        info = {"reward_terms": terms, "time_s": self._t}
        return obs, reward, terminated, truncated, info


class Recovery:
    """The recovery task (tasks/recovery/recovery_task.h): a trained walker wearing the device is
    pushed; the device's policy sees its delayed sensors (10-D for imu+encoder) and sets the hip
    torques (2 sagittal, or 4 with frontal), gated by the fall predictor; the reward is r_walk
    minus the COM-velocity terms and the torque cost, as `exoguard train recovery` trains it.

    walk: the trained walker's folder (e.g. "trained/walk"). device: a trained device's folder
    (its device.toml and predictor/); or instead config (a training config's [env]), sensors,
    actuation and predictor (a predictor folder; None: a gate-less device, always on).
    Episodes end at a fall (terminated) or at the active-time limit (truncated). info carries the
    gate's state, the switch-ons, the applied torques (N m) and the episode's push.
    """

    def __init__(self, walk, device=None, config=None, sensors="imu+encoder", actuation="sagittal",
                 predictor=None):
        opt = lambda v: None if v is None else str(v)
        self._env = _exoguard.RecoveryEnv(str(walk), opt(device), opt(config), str(sensors), str(actuation),
                                          opt(predictor))
        self.observation_space = Box(-np.inf, np.inf, (self._env.observation_size,))
        self.action_space = Box(-np.inf, np.inf, (self._env.action_size,))

    def reset(self, seed=None, options=None):
        """Starts an episode (a start state, a push) drawn from `seed` (an integer >= 0; None
        draws one). No options are defined yet."""
        if options:
            raise ValueError(f"options: unknown keys {sorted(options)}; expected none")
        seed = _episode_seed(seed)
        obs = self._env.reset(int(seed))
        return obs, {"seed": int(seed)}

    def step(self, action):
        obs, reward, terminated, truncated, info = self._env.step(np.asarray(action, dtype=np.float64))
        return obs, reward, terminated, truncated, info
