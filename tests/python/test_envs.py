"""Every shipped single-agent environment through the checker (env_checker.py), plus the
behaviour of the observation, reward and overrides that the checker cannot know."""

import numpy as np
import pytest

import pitch
from conftest import world
from env_checker import check_env, check_time_limit, episode


def toward_ball(cols, num_areas):
    """Ball finding's scripted solver on the state index: column first, then row."""

    def policy(obs):
        agent, ball = divmod(int(obs), num_areas)
        dc = ball % cols - agent % cols
        dr = ball // cols - agent // cols
        if dc:
            return 4 if dc > 0 else 3  # right / left
        if dr:
            return 1 if dr > 0 else 2  # up (+y, row + 1) / down
        return 0

    return policy


@pytest.mark.parametrize("rel,cols", [("ball_finding_402.yaml", 20), ("ball_finding_1602.yaml", 40)])
def test_ball_finding(rel, cols):
    env = pitch.make(world(rel), experiment__max_decisions=60)
    num_areas = cols * cols + 2
    assert env.observation_space == pitch.Discrete(num_areas * num_areas)
    assert env.action_space == pitch.Discrete(5)
    check_env(env, random=False, policy=toward_ball(cols, num_areas), max_steps=60)
    # Random placements: the seed decides the start.
    env = pitch.make(world(rel), experiment__agent__start="random",
                     experiment__ball__position="random")
    check_env(env, random=True, policy=toward_ball(cols, num_areas), max_steps=None)


def test_ball_finding_solver_is_optimal():
    """The scripted path takes the optimum of moves and ends in success with found_reward."""
    env = pitch.make("BallFinding402")
    trace, taken = episode(env, 1, policy=toward_ball(20, 402))
    obs, reward, terminated, truncated = trace[-1]
    assert terminated and not truncated
    assert len(taken) == 17  # the documented optimum on 402 areas
    assert reward == 10.0 + 1.0  # found + one cell of progress shaping


def test_shoot():
    env = pitch.make(world("shoot_vs_keeper.yaml"))
    check_env(env, random=True)


@pytest.mark.parametrize("rel", ["gridworld/windy.yaml", "gridworld/cliff.yaml"])
def test_gridworlds(rel):
    # A random walk terminates within the shipped step limit; with a 40-step limit, 40 moves
    # up (never the goal) end truncated.
    check_env(pitch.make(world(rel)), random=False)
    check_time_limit(pitch.make(world(rel), experiment__max_steps=40), 40)


def test_same_seed_repeats_different_seed_differs(test_seed):
    env = pitch.make(world("shoot_vs_keeper.yaml"))
    a, acts = episode(env, test_seed)
    b, _ = episode(env, test_seed, actions=acts)
    assert a == b
    starts = [env.reset(seed=test_seed + k)[0] for k in range(6)]
    assert len(set(starts)) > 1


def test_make_seed_seeds_the_first_reset():
    a = pitch.make(world("shoot_vs_keeper.yaml"), seed=11)
    b = pitch.make(world("shoot_vs_keeper.yaml"))
    assert a.reset()[0] == b.reset(seed=11)[0]


def test_overrides_dict_and_keywords_agree():
    a = pitch.make("BallFinding402", overrides={"experiment.rewards.step": -2.0})
    b = pitch.make("BallFinding402", experiment__rewards__step=-2.0)
    assert a.resolved_yaml == b.resolved_yaml
    assert "step: -2" in a.resolved_yaml
    a.reset()
    # A stay 17 cells from the ball: the step reward plus the shaping term
    # gamma Phi(s') - Phi(s) = progress * (17 - gamma * 17), progress 1, gamma 0.99.
    assert a.step(0)[1] == pytest.approx(-2.0 + 17 * (1 - 0.99))


def test_team_play_is_not_a_single_agent_env():
    with pytest.raises(pitch.ConfigError, match="parallel_env"):
        pitch.make(world("confrontation_2v2.yaml"))


def test_step_before_reset():
    env = pitch.make("CliffWalking")
    with pytest.raises(RuntimeError, match="before reset"):
        env.step(0)


def test_render_follows_the_robot():
    env = pitch.make("BallFinding402", render_mode="rgb_array")
    env.reset()
    first = env.render()
    assert first.shape == (560, 800, 3)
    for _ in range(3):
        env.step(4)  # right
    assert np.any(env.render() != first)
    assert np.array_equal(env.render(), env.render())
