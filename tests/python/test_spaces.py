"""pitch's own spaces (used when Gymnasium is not importable) behave as Gymnasium's: contains,
seeded sample, seed(), shape, dtype, ==. The suite runs with Gymnasium imported, so the module
is loaded a second time here with `import gymnasium` failing."""

import importlib.util
import sys

import numpy as np
import pytest

import pitch.spaces


def _own_spaces():
    names = ("gymnasium", "gymnasium.spaces")
    saved = {n: sys.modules.get(n) for n in names}
    sys.modules.update(dict.fromkeys(names))  # None: importing them raises ImportError
    try:
        spec = importlib.util.spec_from_file_location("pitch_own_spaces", pitch.spaces.__file__)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    finally:
        sys.modules.update(saved)
    assert not module.GYMNASIUM
    return module


S = _own_spaces()


def test_discrete():
    d = S.Discrete(5)
    assert d.shape == () and d.dtype == np.int64 and d.n == 5
    assert all(x in d for x in (0, 4, np.int64(3), np.array(2)))
    assert not any(d.contains(x) for x in (-1, 5, 1.0, True, "1", np.array([1]), None))
    d.seed(4)
    a = [d.sample() for _ in range(50)]
    d.seed(4)
    assert a == [d.sample() for _ in range(50)]
    assert set(int(x) for x in a) == set(range(5)) and all(d.contains(x) for x in a)
    d.seed(5)
    assert a != [d.sample() for _ in range(50)]
    assert S.Discrete(3, start=2).contains(4) and not S.Discrete(3, start=2).contains(1)
    assert int(d.sample(mask=np.array([0, 0, 1, 0, 0], dtype=np.int8))) == 2
    assert d == S.Discrete(5) and d != S.Discrete(4)
    with pytest.raises(ValueError):
        S.Discrete(0)


def test_box():
    b = S.Box(-1.0, 2.0, shape=(3,), seed=1)
    assert b.shape == (3,) and b.dtype == np.float32 and b.is_bounded()
    x = b.sample()
    assert x.dtype == np.float32 and b.contains(x)
    assert not b.contains(np.array([0.0, 3.0, 0.0], dtype=np.float32))
    assert not b.contains(np.zeros(2, dtype=np.float32))
    b.seed(9)
    s = [b.sample() for _ in range(5)]
    b.seed(9)
    assert all(np.array_equal(u, v) for u, v in zip(s, [b.sample() for _ in range(5)]))
    u = S.Box(np.array([0.0, -np.inf]), np.array([1.0, 0.0]), seed=2)
    assert u.shape == (2,) and not u.is_bounded() and u.contains(u.sample())
    with pytest.raises(ValueError):
        S.Box(1.0, 0.0, shape=(1,))


def test_multi_discrete():
    m = S.MultiDiscrete([3, 3, 3], seed=0)
    x = m.sample()
    assert x.shape == (3,) and m.contains(x)
    assert not m.contains(np.array([0, 3, 0])) and not m.contains(np.array([0, 1]))
    m.seed(1)
    a = m.sample()
    m.seed(1)
    assert np.array_equal(a, m.sample())
