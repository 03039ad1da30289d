"""pitch.keepaway_parallel: keepaway (docs/keepaway.md) with PettingZoo's parallel API, one agent
per keeper: pitch.parallel_env("Keepaway3v2") (or a keepaway world file). The takers play the
study's scripted policy.

Agents are keeper_0 .. keeper_{n-1} (the world's keepers, home robots 0 .. n-1), all live for the
whole episode. Only the keeper with the ball decides: each step is one of its decisions (0
HoldBall, k PassBall to the k-th nearest teammate, Discrete(keepers) for every agent), and the
other keepers' actions are ignored while they play the study's GetOpen and interception
policies, as in the single-agent pitch.KeepawayEnv. Each agent observes the study's state
variables of the current decision (pitch.KeepawayEnv's observation, normalised or raw) followed
by one entry that is 1 for the keeper who holds the ball and decides now, 0 for the others;
infos[agent]["deciding"] says the same and infos[agent]["holder"] names the deciding agent;
benchmark_action(policy) is the study's benchmark keeper's action for it. The
reward, shared by every keeper, is the decision's duration in seconds (the undiscounted return is
the episode's length). The episode ends for all keepers at once: terminated when a taker gets the
ball or it leaves the region, truncated at experiment.max_time or on a physics fault."""

import numpy as np

from . import _pitch, spaces
from .envs import world_path
from .parallel import AgentsBase, _action_index

class KeepawayParallelEnv(AgentsBase):
    """PettingZoo's ParallelEnv over one keepaway match, one agent per keeper."""

    metadata = {"name": "pitch_keepaway_v0", "render_modes": ["rgb_array"],
                "is_parallelizable": True}

    def __init__(self, world="Keepaway3v2", seed=None, overrides=None, observation=None,
                 render_mode=None, **kwargs):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}: only 'rgb_array' is supported")
        self._core = _pitch.KeepawayCore(world_path(world), seed=seed, overrides=overrides,
                                         observation=observation, **kwargs)
        self.render_mode = render_mode
        self.observation = self._core.observation
        keepers = int(self._core.num_actions)  # HoldBall and a pass to each teammate
        self.possible_agents = [f"keeper_{k}" for k in range(keepers)]
        self.agents = []
        low, high = self._core.observation_bounds
        low = np.append(low, np.float32(0)).astype(np.float32)
        high = np.append(high, np.float32(1)).astype(np.float32)
        self._obs_space = spaces.Box(low, high, shape=low.shape, dtype=np.float32)
        self._act_space = spaces.Discrete(keepers)
        self.observation_spaces = {a: self._obs_space for a in self.possible_agents}
        self.action_spaces = {a: self._act_space for a in self.possible_agents}
        self.variable_names = list(self._core.variable_names) + ["deciding"]
        self.state_space = spaces.Box(np.append(low[:-1], np.float32(0)),
                                      np.append(high[:-1], np.float32(keepers - 1)),
                                      dtype=np.float32)
        self._holder = -1
        self._state = None

    def _observe(self, state, holder):
        out = {}
        for k, agent in enumerate(self.possible_agents):
            out[agent] = np.append(state, np.float32(k == holder)).astype(np.float32)
        return out

    def _infos(self, info, holder):
        name = self.possible_agents[holder] if holder >= 0 else None
        return {a: dict(info, holder=name, deciding=a == name) for a in self.possible_agents}

    def reset(self, seed=None, options=None):
        """Starts an episode -> (observations, infos). A seed restarts the match's random stream
        (the same seed and actions repeat the episode). Keepaway has no reset options: `options`
        (PettingZoo's API test passes one) must be None or a dict and is not used."""
        self._check_options(options)
        state, info = self._core.reset(seed=seed)
        self._holder = int(info.pop("holder"))
        self._state = state
        self.agents = list(self.possible_agents)
        return self._observe(state, self._holder), self._infos(info, self._holder)

    def step(self, actions):
        """Every keeper's action (only the deciding one's is used) -> (observations, rewards,
        terminations, truncations, infos)."""
        self._check_actions(actions)
        decider = self.possible_agents[self._holder]
        state, reward, terminated, truncated, info = self._core.step(
            _action_index(decider, actions[decider]))
        self._holder = int(info.pop("holder"))
        self._state = state
        agents = self.agents
        obs = self._observe(state, self._holder)
        infos = self._infos(info, self._holder)
        if terminated or truncated:
            self.agents = []
        return (obs, {a: float(reward) for a in agents}, {a: bool(terminated) for a in agents},
                {a: bool(truncated) for a in agents}, infos)

    def benchmark_action(self, policy="hand_coded"):
        """The action of the study's "random", "hold" or "hand_coded" keeper for the keeper
        deciding now."""
        return self._core.benchmark_action(policy)

    def state(self):
        """The global state: the current decision's state variables (pitch.KeepawayEnv's
        observation) followed by the deciding keeper's index (state_space)."""
        if self._state is None:
            raise RuntimeError("state() before reset()")
        return np.append(self._state, np.float32(self._holder)).astype(np.float32)

    def render(self):
        """The match as an RGB array (560, 800, 3): field, keepers (blue), takers (orange),
        ball."""
        return self._core.render()

    def close(self):
        self._core.close()

    def __repr__(self):
        return f"<pitch.KeepawayParallelEnv {self.possible_agents} ({self.observation})>"
