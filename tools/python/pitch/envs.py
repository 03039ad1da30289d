"""pitch.envs: the Gymnasium-style environments over the C++ cores of pitch._pitch:
make() / Env (one single-agent environment) and VectorEnv (many, stepped in C++ threads)."""

import os

import numpy as np

from . import _pitch, spaces
from ._build_info import SOURCE_DIR

try:  # pragma: no cover - gymnasium is not installed on the build machine
    import gymnasium as _gym

    _ENV_BASES = (_pitch.Env, _gym.Env)
except ImportError:
    _ENV_BASES = (_pitch.Env,)

#: The shipped single-agent worlds by name (pitch.make("BallFinding402") etc.).
WORLDS = {
    "BallFinding402": "worlds/ball_finding_402.yaml",
    "BallFinding1602": "worlds/ball_finding_1602.yaml",
    "ShootVsKeeper": "worlds/shoot_vs_keeper.yaml",
    "WindyGridworld": "worlds/gridworld/windy.yaml",
    "CliffWalking": "worlds/gridworld/cliff.yaml",
}


def world_path(world):
    """A world file path; a name of WORLDS stands for the shipped world file."""
    if isinstance(world, str) and world in WORLDS:
        return os.path.join(SOURCE_DIR, WORLDS[world])
    return os.fspath(world)


#: The shipped worlds with a continuous mode (the physics single-agent experiments).
CONTINUOUS_WORLDS = ("BallFinding402", "BallFinding1602", "ShootVsKeeper")


def _continuous_spaces(core):
    """(observation space, action space) of a continuous-mode core: Box of the poses and
    velocities, Box of the two wheel speeds within +-max_wheel_speed (float32)."""
    low, high = core.observation_bounds
    v = core.max_wheel_speed
    return (spaces.Box(low, high, shape=low.shape, dtype=np.float32),
            spaces.Box(-v, v, shape=(2,), dtype=np.float32))


class Env(*_ENV_BASES):
    """One single-agent environment with Gymnasium's API: reset(seed=, options=) -> (obs, info),
    step(action) -> (obs, reward, terminated, truncated, info), render() -> RGB array, close().
    mode="discrete" (default): observations are the experiment's state index, actions its
    macro-actions. mode="continuous" (physics worlds): observations a float32 vector of poses
    and velocities, actions the two wheel speeds held for steps_per_action physics steps."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, world, seed=None, render_mode=None, overrides=None, mode="discrete",
                 steps_per_action=None, **kwargs):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}: only 'rgb_array' is supported")
        _pitch.Env.__init__(self, world_path(world), seed=seed, overrides=overrides, mode=mode,
                            steps_per_action=steps_per_action, **kwargs)
        if self.mode == "continuous":
            self.observation_space, self.action_space = _continuous_spaces(self)
        else:
            self.observation_space = spaces.Discrete(self.num_states)
            self.action_space = spaces.Discrete(self.num_actions)
        self.render_mode = render_mode
        self.spec = None

    @property
    def unwrapped(self):
        return self

    def __repr__(self):
        return f"<pitch.Env {self.world_name} ({self.kind}, {self.mode})>"

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


def make(world, seed=None, render_mode=None, overrides=None, mode="discrete",
         steps_per_action=None, **kwargs):
    """The environment of a world file (or a name of pitch.WORLDS). `seed` seeds the first
    reset() without a seed (default: the world's seed); overrides are the CLI's --set, as a dict
    {"learning.alpha": 0.3} or keywords with double underscores for dots (learning__alpha=0.3).
    mode: "discrete" (state index, macro-actions) or "continuous" (ball finding and shooting:
    float32 poses and velocities, wheel speeds held for steps_per_action physics steps, default
    the world's experiment.epoch.stay in steps). See docs/python.md."""
    return Env(world, seed=seed, render_mode=render_mode, overrides=overrides, mode=mode,
               steps_per_action=steps_per_action, **kwargs)


class VectorEnv(_pitch.VectorEnv):
    """num_envs environments of one world stepped in C++ on num_threads threads with the GIL
    released; environment i is seeded seed + i (it equals make(world, seed=seed + i)). Batched
    numpy arrays in and out; finished environments auto-reset in Gymnasium 1.0's NEXT_STEP mode
    (the step after an episode ends returns that environment's reset observation, reward 0,
    terminated and truncated False, and ignores its action). mode and steps_per_action as in
    make(): continuous observations are one float32 array (num_envs, D), actions (num_envs, 2)."""

    metadata = {"autoreset_mode": "NextStep"}

    def __init__(self, world, num_envs=8, num_threads=1, seed=None, overrides=None,
                 mode="discrete", steps_per_action=None, **kwargs):
        _pitch.VectorEnv.__init__(self, world_path(world), num_envs=num_envs,
                                  num_threads=num_threads, seed=seed, overrides=overrides,
                                  mode=mode, steps_per_action=steps_per_action, **kwargs)
        n = self.num_envs
        if self.mode == "continuous":
            obs, act = _continuous_spaces(self)
            self.single_observation_space, self.single_action_space = obs, act
            self.observation_space = spaces.Box(np.broadcast_to(obs.low, (n,) + obs.shape),
                                                np.broadcast_to(obs.high, (n,) + obs.shape),
                                                dtype=np.float32)
            self.action_space = spaces.Box(np.broadcast_to(act.low, (n, 2)),
                                           np.broadcast_to(act.high, (n, 2)), dtype=np.float32)
        else:
            self.single_observation_space = spaces.Discrete(self.num_states)
            self.single_action_space = spaces.Discrete(self.num_actions)
            self.observation_space = spaces.MultiDiscrete([self.num_states] * n)
            self.action_space = spaces.MultiDiscrete([self.num_actions] * n)

    def __repr__(self):
        return (f"<pitch.VectorEnv {self.world_name} ({self.mode}) x{self.num_envs} on "
                f"{self.num_threads} threads>")
