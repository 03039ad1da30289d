"""Team play's home team as one Gymnasium agent (pitch.TeamEnv, pitch/Confrontation2v2-v0): the
same match as pitch.parallel_env, step for step, with the robots' observations concatenated,
their actions joint and their rewards summed; seeding; head to head refused."""

import numpy as np
import pytest

import pitch


@pytest.mark.parametrize("name,team", [("Confrontation2v2", 2), ("Confrontation3v3", 3)])
def test_team_env_is_the_parallel_match(name, team):
    env = pitch.TeamEnv(name)
    par = pitch.parallel_env(name)
    assert env.observation_space == pitch.MultiDiscrete(par.coordinate_sizes * team)
    assert env.action_space == pitch.MultiDiscrete([5] * team)
    obs, _ = env.reset(seed=6)
    pobs, _ = par.reset(seed=6)
    assert np.array_equal(obs, np.concatenate([pobs[a] for a in par.possible_agents]))
    env.action_space.seed(6)
    steps = 0
    while True:
        action = env.action_space.sample()
        obs, reward, terminated, truncated, info = env.step(action)
        pobs, prew, _, ptrunc, _ = par.step({a: int(action[i])
                                             for i, a in enumerate(par.possible_agents)})
        steps += 1
        assert np.array_equal(obs, np.concatenate([pobs[a] for a in par.possible_agents]))
        assert reward == pytest.approx(sum(prew.values()))
        assert obs in env.observation_space
        if terminated or truncated:
            break
    assert truncated and not terminated and all(ptrunc.values())  # no terminal state
    assert steps == 150 and "metrics" in info  # experiment.max_decisions


def test_same_seed_repeats_and_seeds_differ():
    env = pitch.TeamEnv("Confrontation2v2", observation="index")
    assert env.observation_space == pitch.MultiDiscrete([26 * 26 * 4 * 2] * 2)

    def rollout(seed):
        obs, _ = env.reset(seed=seed)
        out = [obs.tolist()]
        for t in range(30):
            obs, reward, _, _, _ = env.step([t % 5, (t * 3) % 5])
            out.append((obs.tolist(), reward))
        return out

    assert rollout(2) == rollout(2)
    assert rollout(2) != rollout(3)


def test_head_to_head_and_bad_actions_are_refused():
    with pytest.raises(ValueError, match="head to head"):
        pitch.TeamEnv("Confrontation2v2", experiment__opponent__kind="learning")
    env = pitch.TeamEnv("Confrontation2v2")
    env.reset(seed=0)
    with pytest.raises(ValueError, match="2 macro-actions"):
        env.step(1)
    with pytest.raises(ValueError, match="options"):
        env.reset(options={"x": 1})
