"""Keepaway from Python (pitch.KeepawayEnv, pitch.make("Keepaway3v2")): the keeper with the ball
as the agent over agents::KeepawayEnv; seeding, observations and their bounds, the study's
benchmark keepers, the episode's bookkeeping and bad input."""

import math

import numpy as np
import pytest

import pitch
from conftest import world


def play(env, seed, policy=None, limit=10_000):
    """One episode -> (observations, rewards, last info); policy None: env.benchmark_action."""
    obs, _ = env.reset(seed=seed)
    seen, rewards = [obs], []
    for _ in range(limit):
        action = env.benchmark_action("hand_coded") if policy is None else policy(obs)
        obs, reward, terminated, truncated, info = env.step(action)
        seen.append(obs)
        rewards.append(reward)
        if terminated or truncated:
            return seen, rewards, info
    raise AssertionError("the episode did not end")


def test_make_by_name_gives_the_keeper_with_the_ball():
    env = pitch.make("Keepaway3v2")
    assert isinstance(env, pitch.KeepawayEnv) and env.kind == "keepaway"
    assert env.action_space == pitch.Discrete(3)  # HoldBall, PassBall(1), PassBall(2)
    # the study's 13 variables for 3 v 2, then the deciding keeper's index (per-keeper learners)
    assert env.observation_space.shape == (14,) and env.variable_names[-1] == "keeper"
    assert env.observation_space.is_bounded("both")
    assert np.all(env.observation_space.low == 0) and np.all(env.observation_space.high == 1)
    assert env.variable_names[0] == "dist_K1_C" and env.variable_names[-2] == "min_ang_K3_K1_T"


def test_same_seed_repeats_and_seeds_differ():
    env = pitch.make("Keepaway3v2")
    a = play(env, 4)
    b = play(env, 4)
    assert [o.tobytes() for o in a[0]] == [o.tobytes() for o in b[0]] and a[1] == b[1]
    starts = {env.reset(seed=s)[0].tobytes() for s in range(5)}  # start_jitter moves everyone
    assert len(starts) == 5


def test_return_is_the_episode_duration():
    env = pitch.make("Keepaway3v2")
    _, rewards, info = play(env, 2)
    metrics = info["metrics"]
    assert info["episode_steps"] == len(rewards) == metrics["holds"] + metrics["passes"]
    assert all(r > 0 for r in rewards)
    # The first decision comes one physics tick after kick-off (dt 1/60 s).
    assert sum(rewards) == pytest.approx(metrics["episode_duration"] - 1 / 60, abs=1e-4)
    ended = metrics["end_taker"] + metrics["end_out"] + metrics["end_timeout"]
    assert ended == 1 and info["success"] == bool(metrics["end_timeout"])


def test_observations_stay_in_bounds_and_raw_is_si():
    norm = pitch.make("Keepaway3v2")
    raw = pitch.make("Keepaway3v2", observation="raw")
    assert raw.observation == "raw" and raw.observation_space.is_bounded("both")
    assert raw.observation_space.high[-2] == pytest.approx(math.pi) and raw.observation_space.high[-1] == 2
    diagonal = 1.6 * math.sqrt(2)  # experiment.region of keepaway_3v2.yaml
    for seed in range(3):
        a, _, _ = play(norm, seed)
        b, _, _ = play(raw, seed)
        assert len(a) == len(b)
        for o, r in zip(a, b):
            assert o in norm.observation_space and r in raw.observation_space
            expected = np.minimum(1, np.concatenate([r[:-2] / diagonal, r[-2:] / math.pi]))
            np.testing.assert_allclose(o, expected, rtol=1e-5, atol=1e-6)


def test_hand_coded_keepers_outlast_always_holding():
    # The study's benchmarks: always holding loses the ball to the takers quickly; the
    # hand-coded keeper passes away from them (docs/keepaway.md: 4.70 s over 50 kick-offs).
    env = pitch.make("Keepaway3v2")
    hold = [sum(play(env, s, policy=lambda o: 0)[1]) for s in range(8)]
    hand = [sum(play(env, s)[1]) for s in range(8)]
    assert np.mean(hand) > np.mean(hold)


def test_render_and_info():
    env = pitch.make("Keepaway3v2", render_mode="rgb_array")
    _, info = env.reset(seed=1)
    assert info["holder"] in (0, 1, 2)
    frame = env.render()
    assert frame.shape == (560, 800, 3) and frame.dtype == np.uint8 and frame.std() > 0
    env.close()


def test_overrides_reach_the_world():
    env = pitch.make("Keepaway3v2", experiment__max_time=2.0)
    _, rewards, info = play(env, 1, policy=lambda o: 0)
    assert sum(rewards) <= 2.0 + 1e-6


def test_bad_input():
    env = pitch.make("Keepaway3v2")
    with pytest.raises(RuntimeError, match="before reset"):
        env.step(0)
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"action 3 outside Discrete\(3\)"):
        env.step(3)
    with pytest.raises(TypeError):
        env.step("pass")
    with pytest.raises(ValueError, match="policy 'best'"):
        env.benchmark_action("best")
    with pytest.raises(ValueError, match="observation 'egocentric'"):
        pitch.make("Keepaway3v2", observation="egocentric")
    with pytest.raises(ValueError, match="discrete"):
        pitch.make("Keepaway3v2", mode="continuous")
    with pytest.raises(pitch.ConfigError, match="ball_finding has one agent: use pitch.make"):
        pitch.KeepawayEnv(world("ball_finding_402.yaml"))
    with pytest.raises(pitch.ConfigError, match="keepaway has its own environments"):
        pitch.Env(world("keepaway_3v2.yaml"))  # pitch.Env itself takes no keepaway
    assert isinstance(pitch.make(world("keepaway_4v3.yaml")), pitch.KeepawayEnv)  # by its kind
    with pytest.raises(pitch.ConfigError, match="experiment.max_tme"):
        pitch.make("Keepaway3v2", experiment__max_tme=3)
