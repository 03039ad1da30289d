"""pitch.VectorEnv: batched arrays, NEXT_STEP auto-reset, and environment i equal to a single
environment seeded seed + i under the same actions, at 1 and 2 threads."""

import numpy as np
import pytest

import pitch
from conftest import world


def replay_single(path, seed, actions, overrides):
    """What one environment made with `seed` gives under `actions` with NEXT_STEP auto-reset."""
    env = pitch.make(path, seed=seed, **overrides)
    obs, _ = env.reset()
    out = [(obs, 0.0, False, False)]
    done = False
    for a in actions:
        if done:
            obs, _ = env.reset()
            out.append((obs, 0.0, False, False))
            done = False
            continue
        obs, r, term, trunc, _ = env.step(int(a))
        out.append((obs, r, term, trunc))
        done = term or trunc
    return out


@pytest.mark.parametrize("threads", [1, 2])
@pytest.mark.parametrize("rel,overrides,steps", [
    ("shoot_vs_keeper.yaml", {}, 40),
    ("ball_finding_402.yaml", {"experiment__max_decisions": 7,
                               "experiment__agent__start": "random"}, 30),
    ("gridworld/cliff.yaml", {"experiment__max_steps": 9}, 50),
])
def test_env_i_is_single_env_seeded_s_plus_i(rel, overrides, steps, threads, test_seed):
    path = world(rel)
    n, seed = 5, test_seed
    venv = pitch.VectorEnv(path, num_envs=n, num_threads=threads, seed=seed, **overrides)
    assert venv.num_envs == n and venv.num_threads == threads
    rng = np.random.default_rng(test_seed)
    actions = rng.integers(0, venv.num_actions, size=(steps, n))
    obs, info = venv.reset()
    assert obs.shape == (n,) and isinstance(info, dict)
    assert venv.observation_space.contains(obs.astype(np.int64))
    got = [[(int(obs[i]), 0.0, False, False)] for i in range(n)]
    ends = 0
    for t in range(steps):
        o, r, term, trunc, info = venv.step(actions[t])
        assert o.dtype == np.uint32 and r.dtype == np.float64
        assert term.dtype == np.bool_ and trunc.dtype == np.bool_ and o.shape == (n,)
        assert info["success"].shape == (n,)
        ends += int(term.sum() + trunc.sum())
        for i in range(n):
            got[i].append((int(o[i]), float(r[i]), bool(term[i]), bool(trunc[i])))
    assert ends > 0, "no episode ended: auto-reset untested"
    for i in range(n):
        assert got[i] == replay_single(path, seed + i, actions[:, i], overrides), f"env {i}"


def test_reset_seed_reseeds_every_env():
    path = world("shoot_vs_keeper.yaml")
    venv = pitch.VectorEnv(path, num_envs=4, seed=1)
    a, _ = venv.reset(seed=50)
    singles = [pitch.make(path).reset(seed=50 + i)[0] for i in range(4)]
    assert list(a) == singles
    b, _ = venv.reset(seed=50)
    assert np.array_equal(a, b)


def test_threads_agree():
    path = world("ball_finding_402.yaml")
    kw = dict(experiment__agent__start="random", experiment__max_decisions=20)
    rng = np.random.default_rng(0)
    acts = rng.integers(0, 5, size=(40, 6))
    runs = []
    for threads in (1, 2, 3):
        v = pitch.VectorEnv(path, num_envs=6, num_threads=threads, seed=9, **kw)
        v.reset()
        runs.append([tuple(map(np.ndarray.tolist, v.step(a)[:4])) for a in acts])
    assert runs[0] == runs[1] == runs[2]


def test_bad_actions():
    v = pitch.VectorEnv("CliffWalking", num_envs=3)
    with pytest.raises(RuntimeError, match="before reset"):
        v.step(np.zeros(3, dtype=np.int64))
    v.reset()
    with pytest.raises(ValueError, match="expected 3 actions"):
        v.step(np.zeros(2, dtype=np.int64))
    with pytest.raises(ValueError, match="outside Discrete"):
        v.step(np.array([0, 9, 0]))
    with pytest.raises(ValueError):
        pitch.VectorEnv("CliffWalking", num_envs=0)
