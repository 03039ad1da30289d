"""pitch.parallel: team play with PettingZoo's parallel API (pitch.parallel_env). Agents are
the learning robots: home_0, home_1, ... against the scripted team, plus away_0, ... head to
head (experiment.opponent.kind: learning). Every agent observes its discrete state and picks
one of five macro-actions per decision epoch; episodes end for all agents at once
(truncated at experiment.max_decisions: team play has no terminal state)."""

import functools

from . import _pitch, spaces
from .envs import world_path

try:  # pragma: no cover - pettingzoo is not installed on the build machine
    from pettingzoo import ParallelEnv as _Base
except ImportError:
    _Base = object


class ParallelEnv(_Base):
    """PettingZoo's ParallelEnv over one team-play match."""

    metadata = {"name": "pitch_team_play_v0", "render_modes": ["rgb_array"], "is_parallelizable": True}

    def __init__(self, world, seed=None, overrides=None, **kwargs):
        self._core = _pitch.ParallelCore(world_path(world), seed=seed, overrides=overrides,
                                         **kwargs)
        self.possible_agents = list(self._core.names)
        self.agents = []
        self.render_mode = None
        self._obs_space = spaces.Discrete(self._core.num_states)
        self._act_space = spaces.Discrete(self._core.num_actions)
        self.observation_spaces = {a: self._obs_space for a in self.possible_agents}
        self.action_spaces = {a: self._act_space for a in self.possible_agents}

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

    def reset(self, seed=None, options=None):
        if options:
            raise ValueError("reset(): this environment takes no options")
        obs = self._core.reset(seed)
        self.agents = list(self.possible_agents)
        return dict(zip(self.agents, obs)), {a: {} for a in self.agents}

    def step(self, actions):
        if not self.agents:
            raise RuntimeError("step() before reset() or after the episode ended")
        missing = [a for a in self.agents if a not in actions]
        extra = [a for a in actions if a not in self.agents]
        if missing or extra:
            raise ValueError(f"step(): actions needed for exactly {self.agents}; "
                             f"missing {missing}, unknown {extra}")
        obs, rew, term, trunc = self._core.step([int(actions[a]) for a in self.agents])
        agents = self.agents
        infos = {a: {} for a in agents}
        if any(term) or any(trunc):
            metrics = self._core.episode_metrics()
            for a in agents:
                infos[a]["metrics"] = metrics
            self.agents = []
        return (dict(zip(agents, obs)), dict(zip(agents, rew)), dict(zip(agents, term)),
                dict(zip(agents, trunc)), infos)

    def render(self):
        """The match as an RGB array (560, 800, 3): field, robots (home blue, away orange), ball."""
        return self._core.render()

    def close(self):
        pass

    def __repr__(self):
        return f"<pitch.ParallelEnv {self.possible_agents}>"


def parallel_env(world, seed=None, overrides=None, **kwargs):
    """Team play of a world file (e.g. worlds/confrontation_2v2.yaml) as a PettingZoo
    ParallelEnv; overrides as in pitch.make."""
    return ParallelEnv(world, seed=seed, overrides=overrides, **kwargs)
