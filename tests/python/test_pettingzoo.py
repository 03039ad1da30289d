"""Team play against the real PettingZoo (1.26: the user's copy or ../shared/pydeps): its
parallel_api_test, parallel_seed_test, and parallel_to_aec with the AEC api_test, on every
shipped team-play world by name (against the scripted team and head to head) and on every
shipped keepaway world (one agent per keeper, pitch.KeepawayParallelEnv)."""

import os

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


# Keepaway, one agent per keeper (pitch.KeepawayParallelEnv), on every shipped keepaway world.
KEEPAWAY = list(pitch.KEEPAWAY_WORLDS)


@pytest.mark.parametrize("name", KEEPAWAY)
def test_keepaway_parallel_api_test(name):
    env = pitch.parallel_env(name)
    assert isinstance(env, ParallelEnv) and isinstance(env, pitch.KeepawayParallelEnv)
    parallel_api_test(env, num_cycles=100)


@pytest.mark.parametrize("name", ["Keepaway3v2", "Keepaway5v4"])
def test_keepaway_parallel_seed_test(name):
    parallel_seed_test(lambda: pitch.parallel_env(name), num_cycles=50)


@pytest.mark.parametrize("name", ["Keepaway3v2", "Keepaway4v3"])
def test_keepaway_parallel_to_aec_api_test(name):
    api_test(parallel_to_aec(pitch.parallel_env(name)), num_cycles=100)


def play_keepers(env, seed, policy):
    """One episode with policy(obs, agent) -> action for every keeper; the steps' records."""
    obs, infos = env.reset(seed=seed)
    records = []
    while env.agents:
        actions = {a: policy(obs[a], a) for a in env.agents}
        deciding = [a for a in env.agents if infos[a]["deciding"]]
        obs, rewards, term, trunc, infos = env.step(actions)
        records.append((deciding, actions[deciding[0]], rewards, term, trunc,
                        {a: o.tobytes() for a, o in obs.items()}))
    return records


def test_keepaway_keepers_share_one_match():
    env = pitch.parallel_env("Keepaway4v3")
    single = pitch.make("Keepaway4v3")
    assert env.possible_agents == ["keeper_0", "keeper_1", "keeper_2", "keeper_3"]
    assert env.action_space("keeper_2") == pitch.Discrete(4)
    assert env.observation_space("keeper_0").shape == (single.observation_space.shape[0] + 1,)
    assert env.variable_names[-1] == "deciding"
    obs, infos = env.reset(seed=3)
    s_obs, s_info = single.reset(seed=3)
    for _ in range(40):
        holder = f"keeper_{s_info['holder']}"
        assert [a for a in env.agents if infos[a]["deciding"]] == [holder]
        for a in env.agents:
            np.testing.assert_array_equal(obs[a][:-1], s_obs)  # the decision's state variables
            assert obs[a][-1] == (a == holder) and obs[a] in env.observation_space(a)
        assert env.state() in env.state_space and env.state()[-1] == s_info["holder"]
        action = single.benchmark_action("hand_coded")
        # Every other keeper asks for a pass: only the deciding keeper's action counts.
        actions = {a: action if a == holder else 1 for a in env.agents}
        obs, rewards, term, trunc, infos = env.step(actions)
        s_obs, s_rew, s_term, s_trunc, s_info = single.step(action)
        assert set(rewards.values()) == {s_rew} and s_rew > 0  # shared: the decision's seconds
        assert all(t == s_term for t in term.values()) and all(t == s_trunc for t in trunc.values())
        if s_term or s_trunc:
            assert env.agents == [] and "metrics" in infos["keeper_0"]
            obs, infos = env.reset(seed=4)
            s_obs, s_info = single.reset(seed=4)


def test_keepaway_same_seed_repeats_and_seeds_differ():
    env = pitch.parallel_env("Keepaway3v2")

    def policy(obs, agent):
        return int(np.argmax(obs[:3])) % 3

    assert play_keepers(env, 5, policy) == play_keepers(env, 5, policy)
    firsts = {env.reset(seed=s)[0]["keeper_0"].tobytes() for s in range(4)}
    assert len(firsts) == 4


def test_keepaway_parallel_bad_input(source_dir):
    env = pitch.parallel_env("Keepaway3v2", observation="raw")
    assert env.observation == "raw" and env.observation_space("keeper_0").high[-1] == 1
    with pytest.raises(RuntimeError, match="before reset"):
        env.step({a: 0 for a in env.possible_agents})
    env.reset(seed=0)
    with pytest.raises(ValueError, match="missing"):
        env.step({"keeper_0": 0})
    with pytest.raises(ValueError, match=r"outside Discrete\(3\)"):
        env.step({a: 3 for a in env.agents})
    with pytest.raises(TypeError):
        env.reset(options=3)
    with pytest.raises(ValueError, match="observation 'coordinates'"):
        pitch.parallel_env("Keepaway3v2", observation="coordinates")
    by_file = pitch.parallel_env(os.path.join(source_dir, "worlds", "keepaway_5v4.yaml"))
    assert by_file.possible_agents[-1] == "keeper_4"
    by_file.reset(seed=1)
    frame = by_file.render()
    assert frame.shape == (560, 800, 3) and frame.std() > 0
