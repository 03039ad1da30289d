"""pitch.envs: the Gymnasium environments over the C++ cores of pitch._pitch: make() / Env (one
single-agent environment, a gymnasium.Env when Gymnasium is importable) and VectorEnv (many,
stepped in C++ threads; a gymnasium.vector.VectorEnv when Gymnasium is importable). reset and
step are Python methods with Gymnasium's signatures (inspect.signature works) that call the C++
core once; reset(seed=s) also seeds np_random as gymnasium.Env.reset does."""

import enum
import os
import time

import numpy as np

from . import _pitch, spaces
from ._build_info import SOURCE_DIR

try:
    import gymnasium as _gym
    from gymnasium.vector import AutoresetMode
    from gymnasium.vector import VectorEnv as _GymVectorEnv

    _EnvBase, _VectorBase = _gym.Env, _GymVectorEnv
except ImportError:
    _gym = None
    _EnvBase = _VectorBase = object

    class AutoresetMode(enum.Enum):
        """Gymnasium's vector auto-reset modes (gymnasium.vector.AutoresetMode without it)."""

        NEXT_STEP = "NextStep"
        SAME_STEP = "SameStep"
        DISABLED = "Disabled"


#: The shipped single-agent worlds by name (pitch.make("BallFinding402") etc.).
WORLDS = {
    "BallFinding402": "worlds/ball_finding_402.yaml",
    "BallFinding1602": "worlds/ball_finding_1602.yaml",
    "ShootVsKeeper": "worlds/shoot_vs_keeper.yaml",
    "WindyGridworld": "worlds/gridworld/windy.yaml",
    "CliffWalking": "worlds/gridworld/cliff.yaml",
}

#: The shipped team-play worlds by name (pitch.parallel_env("Confrontation2v2")).
PARALLEL_WORLDS = {
    "Confrontation2v2": "worlds/confrontation_2v2.yaml",
    "Confrontation3v3": "worlds/confrontation_3v3.yaml",
    "Confrontation2v2Tabular": "worlds/confrontation_2v2_tabular.yaml",
}

#: The shipped keepaway worlds by name (pitch.make("Keepaway3v2"): pitch.KeepawayEnv;
#: pitch.parallel_env("Keepaway3v2"): one PettingZoo agent per keeper).
KEEPAWAY_WORLDS = {
    "Keepaway3v2": "worlds/keepaway_3v2.yaml",
    "Keepaway3v2Fast": "worlds/keepaway_3v2_fast.yaml",
    "Keepaway3v2Walkround": "worlds/keepaway_3v2_walkround.yaml",
    "Keepaway4v3": "worlds/keepaway_4v3.yaml",
    "Keepaway5v4": "worlds/keepaway_5v4.yaml",
}

#: Every name pitch.parallel_env takes (PettingZoo has no registry: these are its ids).
PARALLEL_ENV_WORLDS = {**PARALLEL_WORLDS, **KEEPAWAY_WORLDS}

#: Shipped world files with no environment, and why (tests/python/test_registration.py checks
#: that every other worlds/*.yaml has a registered id).
UNREGISTERED_WORLDS = {
    "worlds/msrs_field.yaml": "the bare MSRS field with no experiment (experiment.kind none): "
                              "the default world the experiments extend",
}

#: The shipped worlds with a continuous mode (the physics single-agent experiments).
CONTINUOUS_WORLDS = ("BallFinding402", "BallFinding1602", "ShootVsKeeper")


def world_path(world):
    """A world file path; a name of WORLDS, PARALLEL_WORLDS or KEEPAWAY_WORLDS stands for the
    shipped file."""
    if isinstance(world, str):
        rel = WORLDS.get(world) or PARALLEL_WORLDS.get(world) or KEEPAWAY_WORLDS.get(world)
        if rel:
            return os.path.join(SOURCE_DIR, rel)
    return os.fspath(world)


def _named(world):
    return isinstance(world, str) and (world in WORLDS or world in PARALLEL_WORLDS
                                       or world in KEEPAWAY_WORLDS)


def _is_keepaway(world, overrides, kwargs):
    """Whether `world` (a name or a file) is a keepaway world."""
    if _named(world):
        return world in KEEPAWAY_WORLDS
    return _pitch.world_kind(world_path(world), overrides, **kwargs) == "keepaway"


def _rng(seed):
    """A fresh numpy Generator (Gymnasium's seeding.np_random when Gymnasium is importable)."""
    if _gym is not None:
        from gymnasium.utils import seeding

        return seeding.np_random(seed)
    return np.random.default_rng(seed), seed


def _single_spaces(core):
    """(observation space, action space) of one environment of a core (_pitch.Env or
    _pitch.VectorEnv): discrete Discrete(states) or MultiDiscrete(coordinate sizes), and
    Discrete(actions); continuous the observation Box and the wheel Box(-1, 1, (2,))."""
    if core.mode == "continuous":
        low, high = core.observation_bounds
        return (spaces.Box(low, high, shape=low.shape, dtype=np.float32),
                spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32))
    if core.observation == "coordinates":
        obs = spaces.MultiDiscrete(np.asarray(core.coordinate_sizes, dtype=np.int64))
    else:
        obs = spaces.Discrete(core.num_states)
    return obs, spaces.Discrete(core.num_actions)


def _forward(cls, names):
    """Read-only properties of cls that read the same attribute of self._core."""
    for name in names:
        setattr(cls, name, property(lambda self, n=name: getattr(self._core, n)))
    return cls


_CORE_ATTRS = ("num_states", "num_actions", "mode", "observation", "coordinate_sizes",
               "observation_bounds", "max_wheel_speed", "steps_per_action", "kind",
               "world_name")


class _SingleAgentEnv(_EnvBase):
    """What pitch's single-agent environments share: rendering and closing through their C++
    core (`self._core`), a context manager, and without Gymnasium the `np_random` and
    `unwrapped` a gymnasium.Env would give."""

    def render(self):
        """The current state as an RGB array (height, width, 3), uint8."""
        return self._core.render()

    def close(self):
        """Frees the renderer (may be called again; the environment stays usable)."""
        self._core.close()

    if _gym is None:

        @property
        def np_random(self):
            if self._np_random is None:
                self._np_random, self._np_random_seed = _rng(None)
            return self._np_random

        @property
        def unwrapped(self):
            return self

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


class Env(_SingleAgentEnv):
    """One single-agent environment with Gymnasium's API: reset(*, seed=None, options=None) ->
    (obs, info), step(action) -> (obs, reward, terminated, truncated, info), render() -> RGB
    array, close(). mode="discrete" (default): observation "index" (the state index, tabular
    learners) or "coordinates" (MultiDiscrete), actions the macro-actions. mode="continuous"
    (physics worlds): observation "egocentric" (default; normalised, robot frame) or "world"
    (poses and velocities), actions two wheel speeds in [-1, 1] (fractions of max_wheel_speed)
    held for steps_per_action physics steps."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}
    spec = None

    def __init__(self, world, seed=None, render_mode=None, overrides=None, mode="discrete",
                 observation=None, steps_per_action=None, **kwargs):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}: only 'rgb_array' is supported")
        self._core = _pitch.Env(world_path(world), seed=seed, overrides=overrides, mode=mode,
                                observation=observation, steps_per_action=steps_per_action,
                                **kwargs)
        self.observation_space, self.action_space = _single_spaces(self._core)
        self.render_mode = render_mode
        self._np_random = None
        self._np_random_seed = None

    def reset(self, *, seed=None, options=None):
        """Starts an episode -> (obs, info). A seed restarts the environment's random stream (the
        same seed repeats the episode exactly) and seeds np_random; options must be None or {}."""
        if seed is not None:
            self._np_random, self._np_random_seed = _rng(seed)
        return self._core.reset(seed=seed, options=options)

    def step(self, action):
        """One decision -> (obs, reward, terminated, truncated, info)."""
        return self._core.step(action)

    @property
    def world_seed(self):
        return self._core.world_seed

    @property
    def resolved_yaml(self):
        return self._core.resolved_yaml

    def __repr__(self):
        return f"<pitch.Env {self.world_name} ({self.kind}, {self.mode}, {self.observation})>"



_forward(Env, _CORE_ATTRS)


def make(world, seed=None, render_mode=None, overrides=None, mode="discrete", observation=None,
         steps_per_action=None, **kwargs):
    """The environment of a world file (or a name of pitch.WORLDS). `seed` seeds the first
    reset() without a seed (default: the world's seed); overrides are the CLI's --set, as a dict
    {"learning.alpha": 0.3} or keywords with double underscores for dots (learning__alpha=0.3).
    mode "discrete" (observation "index", the default, or "coordinates") or "continuous"
    (ball finding and shooting; observation "egocentric", the default, or "world"; wheel speeds
    in [-1, 1] held for steps_per_action physics steps). A keepaway world (a name of
    KEEPAWAY_WORLDS or a file) gives a pitch.KeepawayEnv (observation "normalised" or "raw"; no
    mode). See docs/python.md."""
    if _is_keepaway(world, overrides, kwargs):
        if mode != "discrete" or steps_per_action is not None:
            raise ValueError(f"{world}: keepaway's actions are discrete (no mode or "
                             "steps_per_action)")
        from .keepaway import KeepawayEnv

        return KeepawayEnv(world, seed=seed, render_mode=render_mode, overrides=overrides,
                           observation=observation, **kwargs)
    return Env(world, seed=seed, render_mode=render_mode, overrides=overrides, mode=mode,
               observation=observation, steps_per_action=steps_per_action, **kwargs)


def _batched(space, n):
    """The batch of n copies of a single space (Gymnasium's batch_space when importable)."""
    if _gym is not None:
        from gymnasium.vector.utils import batch_space

        return batch_space(space, n)
    if isinstance(space, spaces.Box):
        return spaces.Box(np.broadcast_to(space.low, (n,) + space.shape),
                          np.broadcast_to(space.high, (n,) + space.shape), dtype=space.dtype)
    if isinstance(space, spaces.Discrete):
        return spaces.MultiDiscrete([int(space.n)] * n)
    return spaces.MultiDiscrete(np.broadcast_to(space.nvec, (n,) + space.nvec.shape))


class VectorEnv(_VectorBase):
    """num_envs environments of one world stepped in C++ on num_threads threads with the GIL
    released; environment i is seeded seed + i (it equals make(world, seed=seed + i)). Batched
    numpy arrays in and out; finished environments auto-reset in Gymnasium's NEXT_STEP mode (the
    step after an episode ends returns that environment's reset observation, reward 0,
    terminated and truncated False, and ignores its action). With episode_statistics=True,
    info["episode"] ({"r": return, "l": decisions, "t": wall seconds}) and its mask
    info["_episode"] on the step an episode ends, as Gymnasium's RecordEpisodeStatistics gives
    them (off by default: that wrapper refuses an env that already has them). mode, observation
    and steps_per_action as in make()."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": ["rgb_array"],
                "render_fps": 10}
    spec = None

    def __init__(self, world, num_envs=8, num_threads=1, seed=None, overrides=None,
                 mode="discrete", observation=None, steps_per_action=None, render_mode=None,
                 episode_statistics=False, **kwargs):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}: only 'rgb_array' is supported")
        self._core = _pitch.VectorEnv(world_path(world), num_envs=num_envs,
                                      num_threads=num_threads, seed=seed, overrides=overrides,
                                      mode=mode, observation=observation,
                                      steps_per_action=steps_per_action, **kwargs)
        self.num_envs = self._core.num_envs
        self.render_mode = render_mode
        self.single_observation_space, self.single_action_space = _single_spaces(self._core)
        self.observation_space = _batched(self.single_observation_space, self.num_envs)
        self.action_space = _batched(self.single_action_space, self.num_envs)
        self.closed = False
        self.episode_statistics = bool(episode_statistics)
        self._np_random = None
        self._np_random_seed = None
        self._all = np.ones(self.num_envs, dtype=bool)
        self._all.flags.writeable = False
        self._start_episodes()

    def _start_episodes(self):
        self._returns = np.zeros(self.num_envs)
        self._lengths = np.zeros(self.num_envs, dtype=np.int64)
        self._starts = np.full(self.num_envs, time.perf_counter())
        self._ended = np.zeros(self.num_envs, dtype=bool)

    def reset(self, *, seed=None, options=None):
        """Resets every environment (i with seed + i) -> (obs, info); seeds np_random."""
        if seed is not None:
            self._np_random, self._np_random_seed = _rng(seed)
        self._start_episodes()
        return self._core.reset(seed=seed, options=options)

    def step(self, actions):
        """One step of every environment -> (obs, rewards, terminations, truncations, info)."""
        obs, rewards, terminated, truncated, info = self._core.step(actions)
        info["_success"] = self._all
        if not self.episode_statistics:
            return obs, rewards, terminated, truncated, info
        # Episode statistics: an environment that ended last step was reset by this one.
        restarted = self._ended
        self._returns[restarted] = 0.0
        self._lengths[restarted] = 0
        now = time.perf_counter()
        self._starts[restarted] = now
        live = ~restarted
        self._returns[live] += rewards[live]
        self._lengths[live] += 1
        ended = terminated | truncated
        self._ended = ended
        if ended.any():
            info["episode"] = {"r": np.where(ended, self._returns, 0.0),
                               "l": np.where(ended, self._lengths, 0),
                               "t": np.where(ended, np.round(now - self._starts, 6), 0.0)}
            info["_episode"] = ended
        return obs, rewards, terminated, truncated, info

    def render(self):
        """Every environment's current state as a tuple of RGB arrays (height, width, 3)."""
        return tuple(self._core.render(i) for i in range(self.num_envs))

    def close(self, **kwargs):
        self.closed = True

    if _gym is None:

        @property
        def np_random(self):
            if self._np_random is None:
                self._np_random, self._np_random_seed = _rng(None)
            return self._np_random

        @property
        def unwrapped(self):
            return self

    @property
    def num_threads(self):
        return self._core.num_threads

    def __repr__(self):
        return (f"<pitch.VectorEnv {self.world_name} ({self.mode}) x{self.num_envs} on "
                f"{self.num_threads} threads>")


_forward(VectorEnv, _CORE_ATTRS)
