"""The branches taken when an optional package is importable, without installing it: pandas
(Run.metrics as a DataFrame) and gymnasium (the registration of the shipped worlds), each
tested with a minimal fake module put into sys.modules, and the paths without them."""

import importlib
import sys
import types

import numpy as np
import pytest

import pitch
from conftest import world


class FakeDataFrame:
    """Records what pitch hands pandas.DataFrame."""

    def __init__(self, data):
        self.data = data


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "r"
    return pitch.train(world("gridworld/windy.yaml"), episodes=6, seed=2, out=str(out),
                       progress=False)


def test_metrics_without_pandas_are_a_dict_of_numpy_columns(run, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas raises ImportError
    m = run.metrics
    assert isinstance(m, dict) and list(m) == list(run.metric_columns)
    assert list(m)[0] == "episode" and m["episode"].tolist() == [1, 2, 3, 4, 5, 6]
    assert all(isinstance(c, np.ndarray) and c.dtype == np.float64 for c in m.values())


def test_metrics_with_pandas_are_a_dataframe_of_the_same_columns(run, monkeypatch):
    fake = types.ModuleType("pandas")
    fake.DataFrame = FakeDataFrame
    monkeypatch.setitem(sys.modules, "pandas", fake)
    frame = run.metrics
    assert isinstance(frame, FakeDataFrame)
    columns = run.metric_columns
    assert list(frame.data) == list(columns)  # file order
    for name, col in columns.items():
        assert np.array_equal(frame.data[name], col)


class FakeGymnasium(types.ModuleType):
    """gymnasium.registry and gymnasium.register as pitch.registration uses them."""

    def __init__(self):
        super().__init__("gymnasium")
        self.registry = {}
        self.calls = 0

    def register(self, id, entry_point, kwargs):
        self.calls += 1
        self.registry[id] = (entry_point, kwargs)

    def make(self, env_id):
        entry_point, kwargs = self.registry[env_id]
        module, attr = entry_point.split(":")
        return getattr(importlib.import_module(module), attr)(**kwargs)


def test_without_gymnasium_nothing_is_registered(monkeypatch):
    monkeypatch.setitem(sys.modules, "gymnasium", None)
    assert pitch.registration.register() == []


def test_with_gymnasium_every_shipped_world_is_registered_once(monkeypatch):
    gym = FakeGymnasium()
    monkeypatch.setitem(sys.modules, "gymnasium", gym)
    ids = pitch.registration.register()
    want = [f"pitch/{n}-v0" for n in pitch.WORLDS]
    want += [f"pitch/{n}Continuous-v0" for n in pitch.envs.CONTINUOUS_WORLDS]
    assert ids == want and sorted(gym.registry) == sorted(want)
    assert pitch.registration.register() == want and gym.calls == len(want)  # no re-register
    env = gym.make("pitch/BallFinding1602-v0")
    assert isinstance(env, pitch.Env) and env.mode == "discrete"
    assert env.observation_space == pitch.Discrete(1602 * 1602)
    env = gym.make("pitch/ShootVsKeeperContinuous-v0")
    assert env.mode == "continuous" and env.observation_space.shape == (16,)
    obs, _ = env.reset(seed=1)
    assert env.observation_space.contains(obs)
    cliff = gym.make("pitch/CliffWalking-v0")
    assert cliff.kind == "gridworld"
