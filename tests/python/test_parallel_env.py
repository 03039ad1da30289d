"""pitch.parallel_env against PettingZoo's parallel API rules (written from PettingZoo's
ParallelEnv documentation and its parallel_api_test): possible_agents fixed, agents live
until the step that ends them, every dict keyed by exactly the live agents, observations in
observation_space(agent) (the same object each call), rewards floats, terminations and
truncations bools, seeding repeats and differs, and no step after the end."""

import numpy as np
import pytest

import pitch
from conftest import world


def run_episode(env, seed, rng):
    obs, infos = env.reset(seed=seed)
    trace = [obs]
    while env.agents:
        live = list(env.agents)
        assert set(obs) == set(live) and set(infos) == set(live)
        actions = {a: int(env.action_space(a).sample()) for a in live}
        obs, rew, term, trunc, infos = env.step(actions)
        for d in (obs, rew, term, trunc, infos):
            assert set(d) == set(live)
        for a in live:
            assert env.observation_space(a).contains(obs[a])
            assert isinstance(rew[a], float)
            assert isinstance(term[a], bool) and isinstance(trunc[a], bool)
            assert isinstance(infos[a], dict)
        ended = {a for a in live if term[a] or trunc[a]}
        assert set(env.agents) == set(live) - ended
        trace.append((obs, rew, term, trunc))
    return trace


def check_parallel_env(env, expected_agents):
    assert env.possible_agents == expected_agents
    assert env.max_num_agents == len(expected_agents) and env.agents == []
    for a in env.possible_agents:
        assert env.observation_space(a) is env.observation_space(a)
        assert env.action_space(a) is env.action_space(a)
        env.action_space(a).seed(1)
    rng = np.random.default_rng(0)
    a = run_episode(env, 5, rng)
    for ag in env.possible_agents:
        env.action_space(ag).seed(1)
    b = run_episode(env, 5, rng)
    assert a == b, "the same seed and actions did not repeat the episode"
    assert len(a) - 1 == 12  # the max_decisions cut: truncation for every agent
    assert all(a[-1][3].values()) and not any(a[-1][2].values())
    with pytest.raises(RuntimeError):
        env.step({ag: 0 for ag in env.possible_agents})
    starts = {tuple(env.reset(seed=s)[0].values()) for s in range(6)}
    assert len(starts) > 1, "six seeds gave the same kick-off observations"
    env.reset(seed=1)
    with pytest.raises(ValueError, match="missing"):
        env.step({env.possible_agents[0]: 0})
    with pytest.raises(ValueError, match="outside Discrete"):
        env.step({ag: 7 for ag in env.possible_agents})


def test_team_play_against_the_scripted_team():
    env = pitch.parallel_env(world("confrontation_2v2.yaml"), experiment__max_decisions=12,
                             observation="index")
    check_parallel_env(env, ["home_0", "home_1"])


def test_head_to_head_3v3():
    env = pitch.parallel_env(world("confrontation_3v3.yaml"), experiment__max_decisions=12,
                             observation="index",
                             experiment__opponent__kind="learning",
                             # the shipped 3v3 learner is sarsa-lambda: both teams must use it
                             experiment__opponent__algo="sarsa-lambda")
    check_parallel_env(env, ["home_0", "home_1", "home_2", "away_0", "away_1", "away_2"])


def test_single_agent_world_is_refused():
    with pytest.raises(pitch.ConfigError, match="pitch.make"):
        pitch.parallel_env("BallFinding402", observation="index")


def test_render_team_play():
    env = pitch.parallel_env(world("confrontation_2v2.yaml"), observation="index")
    env.reset(seed=2)
    first = env.render()
    assert first.shape == (560, 800, 3) and first.dtype == np.uint8 and first.std() > 0
    for _ in range(3):
        env.step({a: 4 for a in env.agents})
    assert np.any(env.render() != first)
