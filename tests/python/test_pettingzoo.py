"""Team play against the real PettingZoo (1.26: the user's copy or ../shared/pydeps): its
parallel_api_test, parallel_seed_test, and parallel_to_aec with the AEC api_test, on every
shipped team-play world by name (against the scripted team and head to head)."""

import numpy as np
import pytest
from pettingzoo import ParallelEnv
from pettingzoo.test import api_test, parallel_api_test, parallel_seed_test
from pettingzoo.utils.conversions import parallel_to_aec

import pitch

# PettingZoo's tests warn about what they think is suspicious; every warning fails a test here,
# except the one about an all-zero observation: coordinates [0, 0, 0, 0] are a real state (the
# robot and the ball in area 0, the robot holding the ball, attacker).
pytestmark = [pytest.mark.filterwarnings("error"),
              pytest.mark.filterwarnings("ignore:Observation numpy array is all zeros")]

CASES = [("Confrontation2v2", {}), ("Confrontation3v3", {}),
         ("Confrontation2v2", {"experiment__opponent__kind": "learning"})]


@pytest.mark.parametrize("name,kw", CASES)
def test_parallel_api_test(name, kw):
    env = pitch.parallel_env(name, **kw)
    assert isinstance(env, ParallelEnv)
    parallel_api_test(env, num_cycles=200)


@pytest.mark.parametrize("name,kw", CASES[:2])
def test_parallel_seed_test(name, kw):
    parallel_seed_test(lambda: pitch.parallel_env(name, **kw), num_cycles=50)


@pytest.mark.parametrize("name,kw", CASES)
def test_parallel_to_aec_api_test(name, kw):
    api_test(parallel_to_aec(pitch.parallel_env(name, **kw)), num_cycles=100)


def test_state_and_observations():
    kw = {"experiment__opponent__kind": "learning"}
    env = pitch.parallel_env("Confrontation2v2", **kw)
    index = pitch.parallel_env("Confrontation2v2", observation="index", **kw)
    assert env.coordinate_sizes == [26, 26, 4, 2]  # 6 x 4 grid + 2 goals; 2 roles
    assert index.observation_space("home_0") == pitch.Discrete(26 * 26 * 4 * 2)
    obs, _ = env.reset(seed=4)
    flat, _ = index.reset(seed=4)
    state = env.state()
    assert state in env.state_space
    assert state.tolist() == [flat[a] for a in env.possible_agents]
    for _ in range(20):
        for a in env.possible_agents:
            o = obs[a]
            assert o in env.observation_space(a)
            assert ((o[0] * 26 + o[1]) * 4 + o[2]) * 2 + o[3] == flat[a]
        actions = {a: int(env.action_space(a).sample()) for a in env.agents}
        obs, *_ = env.step(actions)
        flat, *_ = index.step(actions)
        if not env.agents:
            break
    with pytest.raises(TypeError):
        env.reset(options=3)
    with pytest.raises(ValueError, match="'coordinates' or 'index'"):
        pitch.parallel_env("Confrontation2v2", observation="world")
