"""Smoke runs of tools/python/examples/: the PPO learner (PyTorch) for a few updates, through its
command line, ends with its `success_rate: X` line."""

import os
import re
import subprocess
import sys

from pitch._build_info import SOURCE_DIR

EXAMPLE = os.path.join(SOURCE_DIR, "tools", "python", "examples", "ppo_ball_finding.py")


def run_example(*args):
    out = subprocess.run([sys.executable, EXAMPLE, *args], capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stderr
    return out.stdout.strip().splitlines()


def test_ppo_smoke_run():
    lines = run_example("--minutes", "2", "--updates", "3", "--num-envs", "4", "--rollout", "32",
                        "--eval-placements", "3", "--max-decisions", "40")
    assert lines[-2].startswith("3 updates, 384 decisions")
    m = re.fullmatch(r"success_rate: (\d\.\d\d)", lines[-1])
    assert m and float(m.group(1)) in (0.0, 0.33, 0.67, 1.0)


def test_ppo_refuses_bad_arguments():
    out = subprocess.run([sys.executable, EXAMPLE, "--minutes", "0"], capture_output=True,
                         text=True, timeout=60)
    assert out.returncode == 2 and "--minutes" in out.stderr
