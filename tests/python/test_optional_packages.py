"""The optional packages: pandas (Run.metrics as a DataFrame, tested with a minimal fake module
in sys.modules: pandas is not installed here) and the path with neither gymnasium nor
pettingzoo (pitch's own spaces and base classes). Gymnasium and PettingZoo themselves are
tested for real (test_gymnasium.py, test_pettingzoo.py)."""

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


NOTHING_INSTALLED = """
import sys
sys.modules["gymnasium"] = None   # import gymnasium raises ImportError
sys.modules["pettingzoo"] = None
import numpy as np
import pitch
assert pitch.GYMNASIUM_IDS == [] and pitch.registration.register() == []
assert [c.__name__ for c in pitch.Env.__mro__] == ["Env", "_SingleAgentEnv", "object"]
assert pitch.ParallelEnv.__mro__[1:] == (pitch.parallel.AgentsBase, object)
assert pitch.KeepawayParallelEnv.__mro__[1:] == (pitch.parallel.AgentsBase, object)
assert pitch.Box.__module__ == "pitch.spaces"
env = pitch.make("BallFinding402", observation="coordinates")
assert env.observation_space == pitch.MultiDiscrete([402, 402])
obs, info = env.reset(seed=3)
assert obs in env.observation_space and env.np_random is not None
cont = pitch.make("ShootVsKeeper", mode="continuous")
obs, _ = cont.reset(seed=1)
assert obs in cont.observation_space and cont.action_space == pitch.Box(-1, 1, (2,))
obs, r, term, trunc, info = cont.step(cont.action_space.sample())
venv = pitch.VectorEnv("CliffWalking", num_envs=3)
assert venv.metadata["autoreset_mode"] is pitch.AutoresetMode.NEXT_STEP
venv.reset(seed=0)
venv.step(np.zeros(3, dtype=np.int64))
par = pitch.parallel_env("Confrontation2v2")
obs, _ = par.reset(seed=0)
keepers = pitch.parallel_env("Keepaway3v2")
obs, _ = keepers.reset(seed=0)
assert obs["keeper_0"] in keepers.observation_space("keeper_0")
print("ok")
"""


def test_nothing_installed_path():
    """Without gymnasium and pettingzoo pitch uses its own spaces and bases, registers nothing,
    and every environment works (a fresh interpreter: the suite's has both imported)."""
    import os
    import subprocess

    env = dict(os.environ)
    out = subprocess.run([sys.executable, "-c", NOTHING_INSTALLED], env=env, capture_output=True,
                         text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"
