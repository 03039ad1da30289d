"""pitch.VectorEnv: batched arrays, NEXT_STEP auto-reset, and environment i equal to a single
environment seeded seed + i under the same actions, at 1 and 2 threads."""

import time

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


@pytest.mark.parametrize("mode", ["discrete", "continuous"])
def test_pool_hand_over(mode):
    """The pool's hand-over between calls (a polling worker, then one that sleeps when the caller
    comes back late): many short batch steps back to back and some after a pause give, at 2 and
    3 threads, what 1 thread gives, observations, rewards and flags alike."""
    path = world("ball_finding_402.yaml")
    kw = dict(experiment__agent__start="random", experiment__max_decisions=6, mode=mode)
    rng = np.random.default_rng(3)
    n, steps = 13, 120
    acts = (rng.integers(0, 5, size=(steps, n)) if mode == "discrete"
            else rng.uniform(-1, 1, size=(steps, n, 2)).astype(np.float32))
    runs = []
    for threads in (1, 2, 3):
        v = pitch.VectorEnv(path, num_envs=n, num_threads=threads, seed=4, **kw)
        out = [v.reset()[0].tolist()]
        for t, a in enumerate(acts):
            if t % 40 == 39:
                time.sleep(0.002)  # longer than the polling: the workers sleep, then wake
            obs, r, term, trunc, info = v.step(a)
            out.append((obs.tolist(), r.tolist(), term.tolist(), trunc.tolist(),
                        info["success"].tolist()))
        runs.append(out)
    assert any(any(row[2]) or any(row[3]) for row in runs[0][1:]), "no episode ended"
    assert runs[0] == runs[1] == runs[2]


def test_vector_loop_seconds():
    """The benchmark's C++-only VectorEnv loop: (wall, CPU) seconds, both positive; wrong action
    shapes are refused."""
    from pitch import _pitch
    path = world("ball_finding_402.yaml")
    rng = np.random.default_rng(0)
    for mode, acts in (("discrete", rng.integers(0, 5, size=(20, 8))),
                       ("continuous", rng.uniform(-1, 1, size=(20, 8, 2)))):
        wall, cpu = _pitch.vector_loop_seconds(path, acts, num_threads=2, seed=1, mode=mode)
        assert wall > 0 and cpu > 0
    with pytest.raises(ValueError, match="expected \\(steps, num_envs, 2\\)"):
        _pitch.vector_loop_seconds(path, np.zeros((3, 4)), mode="continuous")
    with pytest.raises(ValueError, match="expected \\(steps, num_envs\\)"):
        _pitch.vector_loop_seconds(path, np.zeros((3, 4, 2), dtype=np.int64))
