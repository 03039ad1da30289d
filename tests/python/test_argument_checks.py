"""Issue 29's Python leftovers, checked at the binding entry points: float discrete actions are a
TypeError in the vector and parallel envs (as in the single env), not truncated; a VectorEnv
seed over 2^63 - 1 (the CLI's --seed limit) is refused instead of wrapping seed + i."""

import numpy as np
import pytest

import pitch


def test_vector_env_refuses_float_actions():
    v = pitch.VectorEnv("CliffWalking", num_envs=3)
    v.reset(seed=1)
    with pytest.raises(TypeError, match="ints of the Discrete space"):
        v.step(np.array([1.0, 0.0, 2.0]))
    with pytest.raises(TypeError):
        v.step([1.5, 0, 2])
    # Integer arrays and lists still step.
    assert v.step(np.array([1, 0, 2], dtype=np.int32))[1].shape == (3,)
    assert v.step([1, 0, 2])[1].shape == (3,)


def test_vector_env_refuses_a_seed_that_would_wrap():
    with pytest.raises(pitch.ConfigError, match="must not wrap"):
        pitch.VectorEnv("CliffWalking", num_envs=2, seed=2**64 - 1)
    v = pitch.VectorEnv("CliffWalking", num_envs=2, seed=2**63 - 1)
    v.reset()
    with pytest.raises(pitch.ConfigError, match="must not wrap"):
        v.reset(seed=2**64 - 1)


def test_parallel_env_refuses_float_actions():
    p = pitch.parallel_env("Confrontation2v2")
    p.reset(seed=1)
    with pytest.raises(TypeError, match="int of the Discrete space"):
        p.step({a: 1.5 for a in p.agents})
    obs, rewards, terminated, truncated, infos = p.step({a: np.int64(1) for a in p.agents})
    assert set(rewards) == set(obs)
