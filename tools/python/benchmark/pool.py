#!/usr/bin/env python3
"""pitch Python benchmark: VectorEnv's thread pool without Python. 64 BallFinding402
environments, discrete then continuous, in alternating runs: the C++ half of VectorEnv stepped
from C++ (`_pitch.vector_loop_seconds`: the same environments, pool and auto-reset, no Python
between batch steps) and pitch.VectorEnv stepped from Python, each on 1 and 2 threads; per run
the rate, the ratio 2 threads / 1 thread, CPU microseconds per decision and the cores used,
then the medians. Where the C++ loop's 2-thread CPU per decision exceeds its 1-thread one, the
cost is the pool's (hand-over, caches), not Python's; the gap between the two loops' rates is
Python's serial part of a batch step (the call, the action conversion, the output arrays).
Usage: PYTHONPATH=build/release/tools/python /usr/bin/python3 tools/python/benchmark/pool.py
"""

import argparse
import os
import time

import numpy as np

import pitch
from pitch import _pitch


def python_run(venv, actions):
    """(wall seconds, process CPU seconds) of a reset and len(actions) batch steps."""
    c0, w0 = time.process_time(), time.perf_counter()
    venv.reset(seed=1)
    for row in actions:
        venv.step(row)
    return time.perf_counter() - w0, time.process_time() - c0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=300, help="batch steps of 64 envs per run")
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    world = os.path.join(pitch.envs.SOURCE_DIR, "worlds/ball_finding_402.yaml")
    rng = np.random.default_rng(1)
    decisions = args.steps * 64
    for mode in ("discrete", "continuous"):
        actions = (rng.integers(0, 5, size=(args.steps, 64)) if mode == "discrete" else
                   rng.uniform(-1, 1, size=(args.steps, 64, 2)).astype(np.float32))
        venvs = {t: pitch.VectorEnv(world, num_envs=64, num_threads=t, seed=1, mode=mode)
                 for t in (1, 2)}
        rows = []
        for _ in range(args.repeats):
            row = {}
            for t in (1, 2):
                row["cpp", t] = _pitch.vector_loop_seconds(world, actions, num_threads=t, seed=1,
                                                           mode=mode)
            for t in (1, 2):
                row["py", t] = python_run(venvs[t], actions)
            rows.append(row)
        print(f"\n64 BallFinding402 envs, {mode} mode: decisions/s, CPU us/decision, cores used")
        print(f"{'':<4}{'C++ loop 1t':>12}{'2t':>9}{'ratio':>7}{'CPU 1t':>8}{'2t':>6}"
              f"{'cores':>6} |{'VectorEnv 1t':>13}{'2t':>9}{'ratio':>7}{'CPU 1t':>8}{'2t':>6}"
              f"{'cores':>6}")
        for k, row in enumerate(rows, 1):
            line = f"{k:<4}"
            for loop in ("cpp", "py"):
                (w1, c1), (w2, c2) = row[loop, 1], row[loop, 2]
                line += (f"{decisions / w1:>12,.0f}{decisions / w2:>9,.0f}{w1 / w2:>6.2f}x"
                         f"{c1 / decisions * 1e6:>8.2f}{c2 / decisions * 1e6:>6.2f}"
                         f"{c2 / w2:>6.2f}" + (" |" if loop == "cpp" else ""))
            print(line)
        for loop, name in (("cpp", "C++ loop"), ("py", "VectorEnv")):
            ratio = np.median([r[loop, 1][0] / r[loop, 2][0] for r in rows])
            cpu = np.median([r[loop, 2][1] / r[loop, 1][1] for r in rows])
            print(f"{name}: ratio 2/1 threads median {ratio:.2f}x, CPU per decision 2t/1t "
                  f"median {cpu:.2f}")


if __name__ == "__main__":
    main()
