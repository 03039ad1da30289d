"""pitch: Box2D robot-soccer reinforcement-learning environments, trainers and runs.

    import pitch
    env = pitch.make("BallFinding402")          # or a world file path; overrides as --set
    obs, info = env.reset(seed=3)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

See docs/python.md."""

from ._pitch import ConfigError, Run, load_run, render_run, train
from .envs import WORLDS, Env, VectorEnv, make, world_path
from .parallel import ParallelEnv, parallel_env
from .registration import register
from .spaces import Box, Discrete, MultiDiscrete

GYMNASIUM_IDS = register()

__all__ = ["ConfigError", "Run", "load_run", "render_run", "train", "WORLDS", "Env",
           "VectorEnv", "make", "world_path", "ParallelEnv", "parallel_env", "Box", "Discrete",
           "MultiDiscrete", "GYMNASIUM_IDS"]
