"""pitch.parallel: team play with PettingZoo's parallel API (pitch.parallel_env). Agents are
the learning robots: home_0, home_1, ... against the scripted team, plus away_0, ... head to
head (experiment.opponent.kind: learning). Every agent observes its discrete state and picks
one of five macro-actions per decision epoch; episodes end for all agents at once
(truncated at experiment.max_decisions: team play has no terminal state).

The state index is ((own_area * A + ball_area) * 4 + possession) * roles + role (agents/
confrontation.h); observation="coordinates" (the default) gives those four digits as an int64
array in an integer Box(0, [A-1, A-1, 3, roles-1]) (PettingZoo's API test asks for Box or
Discrete spaces and NumPy observations), observation="index" the index itself (Discrete)."""

import functools
import operator

import numpy as np

from . import _pitch, spaces
from .envs import _is_keepaway, world_path

try:  # pragma: no cover - pettingzoo is not installed on the build machine
    from pettingzoo import ParallelEnv as _Base
except ImportError:
    _Base = object


def _action_index(agent, action):
    """An agent's action as an int of its Discrete space (an int or numpy integer); a float is
    a TypeError, as in the single env, not truncated."""
    try:
        return operator.index(action)
    except TypeError:
        raise TypeError(f"step(): {agent}'s action is an int of the Discrete space, got "
                        f"{action!r}") from None


class AgentsBase(_Base):
    """What pitch's PettingZoo environments share: one observation and one action space object
    for every agent (observation_spaces, action_spaces), the agent counts, and the check of a
    step's actions."""

    @functools.lru_cache(maxsize=None)
    def observation_space(self, agent):
        return self.observation_spaces[agent]

    @functools.lru_cache(maxsize=None)
    def action_space(self, agent):
        return self.action_spaces[agent]

    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    def _check_actions(self, actions):
        """RuntimeError when no episode runs, ValueError unless `actions` has exactly the live
        agents."""
        if not self.agents:
            raise RuntimeError("step() before reset() or after the episode ended")
        missing = [a for a in self.agents if a not in actions]
        extra = [a for a in actions if a not in self.agents]
        if missing or extra:
            raise ValueError(f"step(): actions needed for exactly {self.agents}; "
                             f"missing {missing}, unknown {extra}")

    @staticmethod
    def _check_options(options):
        """TypeError unless options is None or a dict (PettingZoo's API test passes one; pitch's
        environments use none)."""
        if options is not None and not isinstance(options, dict):
            raise TypeError(f"reset(): options must be None or a dict, got {options!r}")


class ParallelEnv(AgentsBase):
    """PettingZoo's ParallelEnv over one team-play match."""

    metadata = {"name": "pitch_team_play_v0", "render_modes": ["rgb_array"], "is_parallelizable": True}

    def __init__(self, world, seed=None, overrides=None, observation="coordinates", **kwargs):
        if observation not in ("coordinates", "index"):
            raise ValueError(f"observation {observation!r}: expected 'coordinates' or 'index'")
        self._core = _pitch.ParallelCore(world_path(world), seed=seed, overrides=overrides,
                                         **kwargs)
        self.possible_agents = list(self._core.names)
        self.agents = []
        self.render_mode = None
        self.observation = observation
        team = sum(a.startswith("home_") for a in self.possible_agents)
        roles = min(team, 3)
        areas = int(round((self._core.num_states / (4 * roles)) ** 0.5))
        if areas * areas * 4 * roles != self._core.num_states:
            raise RuntimeError(f"team play: {self._core.num_states} states are not "
                               f"areas^2 x 4 x {roles} roles")
        self.coordinate_sizes = [areas, areas, 4, roles]
        if observation == "coordinates":
            high = np.array(self.coordinate_sizes, np.int64) - 1
            self._obs_space = spaces.Box(np.zeros(4, np.int64), high, dtype=np.int64)
        else:
            self._obs_space = spaces.Discrete(self._core.num_states)
        self._act_space = spaces.Discrete(self._core.num_actions)
        self.observation_spaces = {a: self._obs_space for a in self.possible_agents}
        self.state_space = spaces.MultiDiscrete([self._core.num_states] * len(self.possible_agents))
        self._state = None
        self.action_spaces = {a: self._act_space for a in self.possible_agents}

    def reset(self, seed=None, options=None):
        """Starts a match -> (observations, infos). A seed restarts the match's random stream
        (the same seed repeats the match under the same actions). Team play has no reset
        options: `options` (PettingZoo's API test passes one) must be None or a dict and is not
        used."""
        self._check_options(options)
        obs = self._core.reset(seed)
        self._state = np.asarray(obs, dtype=np.int64)
        self.agents = list(self.possible_agents)
        return dict(zip(self.agents, self._observations(obs))), {a: {} for a in self.agents}

    def _observations(self, states):
        if self.observation == "index":
            return states
        out = []
        for s in states:
            digits = []
            for n in reversed(self.coordinate_sizes):
                s, d = divmod(s, n)
                digits.append(d)
            out.append(np.array(digits[::-1], dtype=np.int64))
        return out

    def step(self, actions):
        self._check_actions(actions)
        obs, rew, term, trunc = self._core.step([_action_index(a, actions[a]) for a in self.agents])
        self._state = np.asarray(obs, dtype=np.int64)
        agents = self.agents
        infos = {a: {} for a in agents}
        if any(term) or any(trunc):
            metrics = self._core.episode_metrics()
            for a in agents:
                infos[a]["metrics"] = metrics
            self.agents = []
        return (dict(zip(agents, self._observations(obs))), dict(zip(agents, rew)),
                dict(zip(agents, term)),
                dict(zip(agents, trunc)), infos)

    def state(self):
        """The global state: every agent's state index in agent order (an int64 array,
        state_space MultiDiscrete([states] * agents))."""
        if self._state is None:
            raise RuntimeError("state() before reset()")
        return self._state.copy()

    def render(self):
        """The match as an RGB array (560, 800, 3): field, robots (home blue, away orange), ball."""
        return self._core.render()

    def close(self):
        pass

    def __repr__(self):
        return f"<pitch.ParallelEnv {self.possible_agents}>"


def parallel_env(world, seed=None, overrides=None, observation=None, **kwargs):
    """The PettingZoo ParallelEnv of a multi-agent world: a file, or a name of
    pitch.PARALLEL_ENV_WORLDS. Team play ("Confrontation2v2", "Confrontation3v3"): ParallelEnv,
    one agent per learning robot, observation "coordinates" (the default) or "index". Keepaway
    ("Keepaway3v2", "Keepaway4v3", ...): pitch.KeepawayParallelEnv, one agent per keeper,
    observation "normalised" (the default) or "raw". Overrides as in pitch.make."""
    if _is_keepaway(world, overrides, kwargs):
        from .keepaway_parallel import KeepawayParallelEnv

        return KeepawayParallelEnv(world, seed=seed, overrides=overrides, observation=observation,
                                   **kwargs)
    return ParallelEnv(world, seed=seed, overrides=overrides,
                       observation="coordinates" if observation is None else observation,
                       **kwargs)
