"""pitch: Box2D robot-soccer reinforcement-learning environments, trainers and runs.

    import pitch
    env = pitch.make("BallFinding402")          # or a world file path; overrides as --set
    obs, info = env.reset(seed=3)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    env = pitch.make("BallFinding402", mode="continuous")   # egocentric features, wheels in [-1, 1]
    env = gymnasium.make("pitch/BallFinding402Continuous-v0")   # with gymnasium importable

See docs/python.md."""

from . import _pitch
from ._pitch import ConfigError, Run, load_run, render_run
from .envs import (KEEPAWAY_WORLDS, PARALLEL_ENV_WORLDS, PARALLEL_WORLDS, UNREGISTERED_WORLDS,
                   WORLDS, AutoresetMode, Env, VectorEnv, make, world_path)
from .keepaway import KeepawayEnv
from .keepaway_parallel import KeepawayParallelEnv
from .team import TeamEnv
from .parallel import ParallelEnv, parallel_env
from .registration import register
from .spaces import Box, Discrete, MultiDiscrete
from .tools import eval, report, simulate, sweep  # noqa: A004 (eval: the CLI's name)

GYMNASIUM_IDS = register()


def train(world, **kwargs):
    """Trains like `pitch train` (world: a file or a name of pitch.WORLDS) and returns the Run:
    train(world, *, algo=None, episodes=None, seed=None, out=None, progress=True,
    checkpoint_every=None, record_episodes=None, placements=None, overrides=None, **overrides);
    placements K is `--placements K` (evaluation.placements, recorded in config.yaml).
    Ctrl-C stops at the next episode boundary with a checkpoint (KeyboardInterrupt)."""
    progress = kwargs.get("progress", True)
    if not (progress is None or isinstance(progress, bool) or callable(progress)):
        raise TypeError(f"progress: expected a bool or a callable, got {progress!r}")
    return _pitch.train(world_path(world), **kwargs)

__all__ = ["ConfigError", "Run", "load_run", "render_run", "train", "WORLDS", "PARALLEL_WORLDS",
           "KEEPAWAY_WORLDS", "PARALLEL_ENV_WORLDS", "UNREGISTERED_WORLDS", "AutoresetMode", "Env",
           "VectorEnv", "KeepawayEnv", "KeepawayParallelEnv", "TeamEnv", "make",
           "world_path", "ParallelEnv", "parallel_env", "Box", "Discrete", "MultiDiscrete",
           "GYMNASIUM_IDS", "simulate", "sweep", "eval", "report"]
