"""pitch.keepaway: keepaway (Stone, Sutton and Kuhlmann 2005; docs/keepaway.md) as a single-agent
Gymnasium environment, pitch.make("Keepaway3v2") or gymnasium.make("pitch/Keepaway3v2-v0").

The agent is the keeper with the ball: at each of its decisions it picks 0 (HoldBall) or k
(PassBall to the k-th nearest teammate), Discrete(keepers); the other keepers and the takers
play the study's fixed policies in between (agents/keepaway.h). The reward of a decision is its
duration in seconds, so the undiscounted return is the episode's length. An episode terminates
when a taker gets the ball or the ball leaves the region, and is truncated at
experiment.max_time (info["success"] True: the keepers kept it) or on a physics fault.

Observations are the study's state variables (13 for 3 v 2, names in variable_names):
observation="normalised" (the default) divides distances by the region's diagonal (clamped at 1)
and angles by pi, a Box(0, 1); observation="raw" keeps SI units (m, rad) in a Box bounded by the
arena's diagonal and pi. benchmark_action(policy) gives the action of the study's "random",
"hold" or "hand_coded" keeper in the current state, the baselines a learner must beat."""

import numpy as np

from . import _pitch, spaces
from .envs import _SingleAgentEnv, _rng, world_path


class KeepawayEnv(_SingleAgentEnv):
    """The keeper with the ball of one keepaway match, with Gymnasium's API (reset, step,
    render, close)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}
    spec = None

    def __init__(self, world="Keepaway3v2", seed=None, render_mode=None, overrides=None,
                 observation=None, **kwargs):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}: only 'rgb_array' is supported")
        self._core = _pitch.KeepawayCore(world_path(world), seed=seed, overrides=overrides,
                                         observation=observation, **kwargs)
        low, high = self._core.observation_bounds
        self.observation_space = spaces.Box(low, high, shape=low.shape, dtype=np.float32)
        self.action_space = spaces.Discrete(self._core.num_actions)
        self.render_mode = render_mode
        self._np_random = None
        self._np_random_seed = None

    def reset(self, *, seed=None, options=None):
        """Starts an episode -> (obs, info) (info["holder"]: the keeper deciding). A seed
        restarts the match's random stream (the same seed and actions repeat the episode) and
        seeds np_random; options must be None or {}."""
        if seed is not None:
            self._np_random, self._np_random_seed = _rng(seed)
        return self._core.reset(seed=seed, options=options)

    def step(self, action):
        """One decision of the keeper with the ball -> (obs, reward, terminated, truncated,
        info); info has "success", "duration" (s) and "holder", and "episode_steps" and
        "metrics" when the episode ends."""
        return self._core.step(action)

    def benchmark_action(self, policy="hand_coded"):
        """The action of the study's "random", "hold" or "hand_coded" keeper now."""
        return self._core.benchmark_action(policy)

    @property
    def observation(self):
        return self._core.observation

    @property
    def variable_names(self):
        return list(self._core.variable_names)

    @property
    def num_actions(self):
        return self._core.num_actions

    @property
    def kind(self):
        return "keepaway"

    @property
    def world_name(self):
        return self._core.world_name

    @property
    def world_seed(self):
        return self._core.world_seed

    def __repr__(self):
        return f"<pitch.KeepawayEnv {self.world_name} ({self.observation})>"

