"""pitch.train, pitch.load_run, Run and pitch.render_run: the same run as `pitch train`
(byte-identical metrics.csv and tables), numpy views of the tables, Ctrl-C at an episode
boundary with a checkpoint that `pitch train --resume` continues identically."""

import json
import signal
import subprocess

import numpy as np
import pytest

import pitch
from conftest import world


def cli_train(pitch_bin, out, *args):
    subprocess.run([pitch_bin, "train", *args, "--out", str(out), "--quiet"], check=True)


@pytest.mark.parametrize("rel,algo", [("ball_finding_402.yaml", "sarsa"),
                                      ("gridworld/cliff.yaml", "q-learning"),
                                      ("shoot_vs_keeper.yaml", "optimized-sarsa")])
def test_cli_and_python_write_identical_runs(pitch_bin, tmp_path, rel, algo):
    path = world(rel)
    cli_train(pitch_bin, tmp_path / "cli", path, "--algo", algo, "--episodes", "12", "--seed", "5",
              "--set", "learning.gamma=0.95")
    run = pitch.train(path, algo=algo, episodes=12, seed=5, out=str(tmp_path / "py"),
                      progress=False, learning__gamma=0.95)
    for f in ("metrics.csv", "q.qtable", "config.yaml"):
        assert (tmp_path / "cli" / f).read_bytes() == (tmp_path / "py" / f).read_bytes(), f
    other = pitch.train(path, algo=algo, episodes=12, seed=6, out=str(tmp_path / "py6"),
                        progress=False, learning__gamma=0.95)
    assert (tmp_path / "py6" / "metrics.csv").read_bytes() != (tmp_path / "py" / "metrics.csv").read_bytes()
    assert run.summary["seed"] == 5 and other.summary["seed"] == 6


def test_run_contents(pitch_bin, tmp_path):
    cli_train(pitch_bin, tmp_path / "cli", world("ball_finding_402.yaml"), "--episodes", "20")
    run = pitch.load_run(str(tmp_path / "cli"))
    assert run.kind == "ball_finding" and run.world_name == "ball_finding_402"
    header = (tmp_path / "cli" / "metrics.csv").read_text().splitlines()[0].split(",")
    assert list(run.metric_columns) == header
    assert all(c.dtype == np.float64 and c.shape == (20,) for c in run.metric_columns.values())
    assert list(run.metric_columns["episode"]) == list(range(1, 21))
    summary = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert run.summary == summary

    q = run.q_table()
    assert q.shape == (402 * 402, 5) and q.dtype == np.float32
    assert not q.flags.owndata and not q.flags.writeable
    assert np.shares_memory(q, run.q_table())  # one table, views of it
    raw = (tmp_path / "cli" / "q.qtable").read_bytes()
    assert q.tobytes() in raw  # the file's payload, values as stored
    assert np.any(q != -5.0)   # learned (initial_q is -5)
    visits = run.state_visits()
    assert visits.shape == (402 * 402,) and visits.dtype == np.uint64
    assert int(visits.sum()) == summary["decisions"]  # every decision, in the state it was made in
    path = run.greedy_path()
    assert list(path) == summary["greedy_area_path"] and len(path) == summary["greedy_steps"] + 1
    del run
    assert float(q.sum()) == float(q.sum())  # the view keeps its table alive
    with pytest.raises(pitch.ConfigError, match="no such table"):
        pitch.load_run(str(tmp_path / "cli")).q_table("q_entity7.qtable")


def test_gridworld_greedy_path(tmp_path):
    run = pitch.train(world("gridworld/cliff.yaml"), episodes=300, seed=2,
                      out=str(tmp_path / "r"), progress=False)
    cells = run.greedy_path()
    assert cells.shape == (len(run.summary["greedy_path"]), 2) and list(cells[0]) == [3, 0]
    assert cells.tolist() == run.summary["greedy_path"]


def test_load_run_refuses_a_broken_run(tmp_path):
    run = pitch.train(world("gridworld/windy.yaml"), episodes=5, out=str(tmp_path / "r"),
                      progress=False)
    (tmp_path / "r" / "summary.json").write_text("{")
    with pytest.raises(pitch.ConfigError, match="summary.json"):
        pitch.load_run(run.path)


def test_ctrl_c_stops_at_an_episode_boundary_with_a_checkpoint(pitch_bin, tmp_path):
    path = world("ball_finding_402.yaml")
    seen = []

    def progress(done, total, note):
        seen.append(done)
        if done == 3:
            signal.raise_signal(signal.SIGINT)  # as Ctrl-C: Python's handler flags it

    with pytest.raises(KeyboardInterrupt, match="after episode 3"):
        pitch.train(path, episodes=10, seed=3, out=str(tmp_path / "stopped"), progress=progress)
    assert seen == [1, 2, 3]
    assert (tmp_path / "stopped" / "checkpoint.json").is_file()
    assert not (tmp_path / "stopped" / "summary.json").exists()
    subprocess.run([pitch_bin, "train", "--resume", str(tmp_path / "stopped"), "--quiet"],
                   check=True)
    whole = pitch.train(path, episodes=10, seed=3, out=str(tmp_path / "whole"), progress=False)
    assert ((tmp_path / "stopped" / "metrics.csv").read_bytes()
            == (tmp_path / "whole" / "metrics.csv").read_bytes())
    assert whole.summary["episodes"] == 10


def test_progress_exception_stops_and_propagates(tmp_path):
    def progress(done, total, note):
        if done == 2:
            raise ValueError("enough")

    with pytest.raises(ValueError, match="enough"):
        pitch.train(world("gridworld/windy.yaml"), episodes=6, out=str(tmp_path / "r"),
                    progress=progress)
    assert (tmp_path / "r" / "checkpoint.json").is_file()


def test_train_errors(tmp_path):
    with pytest.raises(pitch.ConfigError, match="^--episodes: training.episodes"):
        pitch.train(world("gridworld/windy.yaml"), episodes=0, out=str(tmp_path / "a"))
    with pytest.raises(pitch.ConfigError, match="^--set:1:1: learning.alpah: unknown key"):
        pitch.train(world("gridworld/windy.yaml"), learning__alpah=1, out=str(tmp_path / "b"))
    with pytest.raises(TypeError, match="progress"):
        pitch.train(world("gridworld/windy.yaml"), progress="yes", out=str(tmp_path / "c"))
    assert not any((tmp_path / d).exists() for d in "abc")


def test_render_run(tmp_path):
    run = pitch.train(world("ball_finding_402.yaml"), episodes=10, seed=1,
                      out=str(tmp_path / "r"), progress=False)
    files = pitch.render_run(run, episodes=[1, 10])
    pngs = [f for f in files if f.endswith(".png")]
    assert len(pngs) >= 2
    images = [open(f, "rb").read() for f in pngs]
    assert all(i.startswith(b"\x89PNG\r\n\x1a\n") for i in images)
    assert len(set(images)) == len(images)
    with pytest.raises(pitch.ConfigError):
        pitch.render_run(run, episodes=[7])  # not recorded
