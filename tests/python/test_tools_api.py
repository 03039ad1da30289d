"""pitch.simulate, pitch.sweep and pitch.report: the CLI's jobs as functions, giving the same
files as `pitch simulate`, `pitch sweep` and `pitch report`."""

import json
import os
import subprocess

import pytest

import pitch
from conftest import world


def test_simulate_matches_the_cli(pitch_bin, tmp_path):
    r = pitch.simulate("BallFinding402", seconds=2.0, drive="chase", out=tmp_path / "py")
    cli = subprocess.run([pitch_bin, "simulate", world("ball_finding_402.yaml"), "--seconds",
                          "2", "--quiet", "--out", str(tmp_path / "cli")],
                         capture_output=True, text=True, check=True)
    assert r["final_hash"] == cli.stdout.strip().splitlines()[-1]
    assert r["physics_steps"] == 120 and r["seconds"] == pytest.approx(2.0, rel=1e-5)
    a = (tmp_path / "py" / "snapshots.csv").read_bytes()
    assert a == (tmp_path / "cli" / "snapshots.csv").read_bytes()


def test_simulate_seed_and_errors(tmp_path):
    noisy = dict(noise__wheel_jitter=0.05, drive="random", seconds=1.0)
    a = pitch.simulate(world("msrs_field.yaml"), seed=3,
                       out=tmp_path / "a", **noisy)
    b = pitch.simulate(world("msrs_field.yaml"), seed=4, out=tmp_path / "b", **noisy)
    c = pitch.simulate(world("msrs_field.yaml"), seed=3, out=tmp_path / "c", **noisy)
    assert a["random"] and a["final_hash"] == c["final_hash"] != b["final_hash"]
    with pytest.raises(pitch.ConfigError, match="seed"):
        pitch.simulate(world("msrs_field.yaml"), seed=3, out=tmp_path / "d", seconds=1.0)
    with pytest.raises(pitch.ConfigError, match="alpah"):
        pitch.simulate("BallFinding402", out=tmp_path / "e", learning__alpah=0.3)


def test_sweep_and_report(tmp_path):
    sweep_file = tmp_path / "tiny.yaml"
    sweep_file.write_text(
        f"name: tiny\nworld: {world('gridworld/cliff.yaml')}\n"
        "set: {training.episodes: 20}\n"
        "vary:\n  algo:\n    key: learning.algo\n    values: [sarsa, q-learning]\n"
        "seeds: [1, 2]\n")
    lines = []
    r = pitch.sweep(sweep_file, out=tmp_path / "sweep", jobs=2, log=lines.append)
    assert (r["total"], r["ran"], r["failed"]) == (4, 4, 0) and lines
    assert json.loads((tmp_path / "sweep" / "index.json").read_text())
    again = pitch.sweep(sweep_file, out=tmp_path / "sweep", resume=True)
    assert (again["ran"], again["skipped"]) == (0, 4)
    rep = pitch.report(tmp_path / "sweep", out=tmp_path / "report")
    assert isinstance(rep, dict)
    assert os.path.exists(tmp_path / "report" / "report.md")
    assert json.loads((tmp_path / "report" / "report.json").read_text()) == rep
    with pytest.raises(pitch.ConfigError):
        pitch.report(tmp_path / "nothing", out=tmp_path / "r2")


def test_eval_matches_the_cli(pitch_bin, tmp_path):
    # pitch.eval and `pitch eval` are one call (runs::run_evaluate): the same eval.json, the
    # same lines; bad arguments raise pitch.ConfigError with the CLI's limits.
    run = pitch.train("BallFinding402", episodes=5, seed=2, out=str(tmp_path / "run"),
                      progress=False, record_episodes="none")
    r = pitch.eval(run, placements=4, seed=3, out=tmp_path / "py")
    cli = subprocess.run([pitch_bin, "eval", str(tmp_path / "run"), "--placements", "4", "--seed",
                          "3", "--out", str(tmp_path / "cli")],
                         capture_output=True, text=True, check=True)
    py_json = json.loads((tmp_path / "py" / "eval.json").read_text())
    cli_json = json.loads((tmp_path / "cli" / "eval.json").read_text())
    assert py_json == cli_json
    assert r["placements"] == cli_json["placements"] and r["written"].endswith("eval.json")
    assert cli.stdout.startswith(r["report"])
    assert pitch.eval(tmp_path / "run", placements=4, seed=4)["placements"] != r["placements"]
    for bad in (dict(placements=-1), dict(placements=100001), dict(seed=-1)):
        with pytest.raises(pitch.ConfigError):
            pitch.eval(run, **bad)
    (tmp_path / "file").write_text("x")
    with pytest.raises(pitch.ConfigError, match="file"):
        pitch.eval(run, out=tmp_path / "file")
    with pytest.raises(pitch.ConfigError):
        pitch.eval(tmp_path / "nothing")


def test_train_placements_is_the_world_key(tmp_path):
    # placements=K is `--placements K`: evaluation.placements in config.yaml (so in the run's
    # hash), refused where it has no effect.
    run = pitch.train("BallFinding402", episodes=3, placements=2, out=str(tmp_path / "run"),
                      progress=False, record_episodes="none")
    assert "placements: 2" in (tmp_path / "run" / "config.yaml").read_text()
    assert run.summary["placements"]["runs"] == 2
    with pytest.raises(pitch.ConfigError, match="^--placements: evaluation.placements"):
        pitch.train(world("gridworld/cliff.yaml"), placements=2, out=str(tmp_path / "g"),
                    progress=False)
    with pytest.raises(pitch.ConfigError, match="^--placements: evaluation.placements"):
        pitch.train("BallFinding402", placements=10**9, out=str(tmp_path / "x"), progress=False)


def test_render_run_into_a_file_is_a_config_error(tmp_path):
    run = pitch.train("BallFinding402", episodes=2, out=str(tmp_path / "run"), progress=False,
                      record_episodes="none")
    (tmp_path / "file").write_text("x")
    with pytest.raises(pitch.ConfigError, match="exists and is not a directory"):
        pitch.render_run(run, out=str(tmp_path / "file"))
