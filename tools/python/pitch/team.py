"""pitch.team: team play (docs/confrontation.md) as a single-agent Gymnasium environment, one
controller for the whole home team against the scripted one: pitch.TeamEnv("Confrontation2v2")
or gymnasium.make("pitch/Confrontation2v2-v0"). pitch.parallel_env is the same match with one
PettingZoo agent per robot.

The observation is every home robot's state, in agent order (home_0, home_1, ...): with
observation="coordinates" (the default) the four coordinates of each (own area, ball area,
possession, role; pitch.parallel) concatenated, a MultiDiscrete of team x 4 values; with
observation="index" each robot's state index, MultiDiscrete([states] * team). The action is
every home robot's macro-action, MultiDiscrete([5] * team). The reward is the sum of the home
robots' rewards (the run engine's per-episode reward columns sum them the same way). Team play
has no terminal state: an episode is truncated at experiment.max_decisions. Head to head
(experiment.opponent.kind: learning) has two sides to control: use pitch.parallel_env."""

import numpy as np

from . import spaces
from .envs import _SingleAgentEnv, _rng
from .parallel import ParallelEnv


class TeamEnv(_SingleAgentEnv):
    """The home team of one team-play match as one agent, with Gymnasium's API."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}
    spec = None

    def __init__(self, world="Confrontation2v2", seed=None, render_mode=None, overrides=None,
                 observation="coordinates", **kwargs):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}: only 'rgb_array' is supported")
        self._match = ParallelEnv(world, seed=seed, overrides=overrides,
                                  observation=observation, **kwargs)
        away = [a for a in self._match.possible_agents if not a.startswith("home_")]
        if away:
            raise ValueError(f"TeamEnv: {away} learn too (head to head): use pitch.parallel_env")
        self.agents = list(self._match.possible_agents)
        one = self._match.observation_space(self.agents[0])
        team = len(self.agents)
        if observation == "coordinates":
            nvec = np.tile(np.asarray(self._match.coordinate_sizes, np.int64), team)
        else:
            nvec = np.full(team, int(one.n), np.int64)
        self.observation_space = spaces.MultiDiscrete(nvec)
        self.action_space = spaces.MultiDiscrete(
            np.full(team, int(self._match.action_space(self.agents[0]).n), np.int64))
        self.render_mode = render_mode
        self._np_random = None
        self._np_random_seed = None

    def _joint(self, obs):
        return np.concatenate([np.atleast_1d(np.asarray(obs[a], np.int64)) for a in self.agents])

    def reset(self, *, seed=None, options=None):
        """Starts a match -> (obs, info). A seed restarts the match's random stream and seeds
        np_random; options must be None or {}."""
        if options:
            raise ValueError("reset(): this environment takes no options")
        if seed is not None:
            self._np_random, self._np_random_seed = _rng(seed)
        obs, _ = self._match.reset(seed=seed)
        return self._joint(obs), {}

    def step(self, action):
        """Every home robot's macro-action -> (obs, reward, terminated, truncated, info)."""
        action = np.asarray(action)
        if action.shape != (len(self.agents),):
            raise ValueError(f"step(): expected {len(self.agents)} macro-actions (one per home "
                             f"robot), got {action!r}")
        obs, rewards, term, trunc, infos = self._match.step(
            {a: int(action[i]) for i, a in enumerate(self.agents)})
        info = {}
        if "metrics" in infos[self.agents[0]]:
            info["metrics"] = infos[self.agents[0]]["metrics"]
        reward = float(sum(rewards[a] for a in self.agents))
        return (self._joint(obs), reward, any(term.values()), any(trunc.values()), info)

    def render(self):
        """The match as an RGB array (560, 800, 3)."""
        return self._match.render()

    def close(self):
        self._match.close()

    @property
    def kind(self):
        return "confrontation"

    def __repr__(self):
        return f"<pitch.TeamEnv {self.agents}>"
