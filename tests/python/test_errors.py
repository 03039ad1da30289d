"""Bad worlds and overrides raise pitch.ConfigError whose message is the CLI's located one-line
message (compared with `pitch validate`'s stderr for the same input)."""

import subprocess

import pytest

import pitch
from conftest import world


def cli_error(pitch_bin, *args):
    p = subprocess.run([pitch_bin, "validate", *args], capture_output=True, text=True)
    assert p.returncode == 2, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1
    return lines[0]


def test_unknown_override_key(pitch_bin):
    path = world("ball_finding_1602.yaml")
    with pytest.raises(pitch.ConfigError) as e:
        pitch.make(path, learning__alpah=0.3)
    assert str(e.value) == cli_error(pitch_bin, path, "--set", "learning.alpah=0.3")
    assert str(e.value).startswith("--set:1:1: learning.alpah: unknown key")


def test_bad_value_in_second_override(pitch_bin):
    path = world("ball_finding_402.yaml")
    with pytest.raises(pitch.ConfigError) as e:
        pitch.make(path, overrides={"learning.gamma": 0.9, "learning.alpha": "high"})
    assert str(e.value) == cli_error(pitch_bin, path, "--set", "learning.gamma=0.9", "--set",
                                     "learning.alpha=high")
    assert str(e.value).startswith("--set:2:")


def test_bad_world_file(pitch_bin, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("extends: %s\nname: bad\nexperiment:\n  max_decisons: 3\n"
                   % world("ball_finding_402.yaml"))
    with pytest.raises(pitch.ConfigError) as e:
        pitch.make(str(bad))
    assert str(e.value) == cli_error(pitch_bin, str(bad))
    assert str(e.value).startswith(f"{bad}:4:3: experiment.max_decisons")


def test_missing_file(pitch_bin, tmp_path):
    missing = str(tmp_path / "nope.yaml")
    with pytest.raises(pitch.ConfigError) as e:
        pitch.VectorEnv(missing, num_envs=2)
    assert str(e.value) == cli_error(pitch_bin, missing)


def test_key_without_effect_is_refused(pitch_bin):
    path = world("ball_finding_402.yaml")
    with pytest.raises(pitch.ConfigError) as e:
        pitch.make(path, learning__beta=0.5)
    assert str(e.value) == cli_error(pitch_bin, path, "--set", "learning.beta=0.5")


def test_bad_override_value_type():
    with pytest.raises(TypeError):
        pitch.make("BallFinding402", learning__alpha={"a": 1})
