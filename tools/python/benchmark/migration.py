#!/usr/bin/env python3
"""pitch Python benchmark: what an environment moving between cores costs. One VectorEnv of 64
BallFinding402 environments on one thread, stepped with the thread pinned to CPU 0 throughout,
then with the thread moved to the other CPU before every step (as a pool that hands an
environment to whichever thread is free would move it), alternating, `--repeats` times; prints
the thread's CPU microseconds per decision of each (CPU time: a loaded machine inflates it far
less than wall time). Linux only (os.sched_setaffinity), at least 2 CPUs.
Usage: PYTHONPATH=build/release/tools/python /usr/bin/python3 tools/python/benchmark/migration.py
"""

import argparse
import os
import time

import numpy as np

import pitch


def cpu_per_decision(world, mode, actions, move):
    venv = pitch.VectorEnv(world, num_envs=actions.shape[1], num_threads=1, seed=1, mode=mode)
    venv.reset(seed=1)
    os.sched_setaffinity(0, {0})
    cpu = 0.0
    for k, row in enumerate(actions):
        if move:
            os.sched_setaffinity(0, {k % 2})
        start = time.thread_time()
        venv.step(row)
        cpu += time.thread_time() - start
    return cpu / actions.size * 1e6 if mode == "discrete" else cpu / (actions.size / 2) * 1e6


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=800, help="VectorEnv steps per run")
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    cpus = os.sched_getaffinity(0)
    if not {0, 1} <= cpus:
        raise SystemExit("migration.py: needs CPUs 0 and 1")
    rng = np.random.default_rng(1)
    world = os.path.join(pitch.envs.SOURCE_DIR, "worlds/ball_finding_402.yaml")
    print(f"{'mode':<12}{'same core, us/decision':>26}{'moved every step':>20}")
    try:
        for mode in ("continuous", "discrete"):
            if mode == "discrete":
                actions = rng.integers(0, 5, size=(args.steps, 64))
            else:
                actions = rng.uniform(-1, 1, size=(args.steps, 64, 2)).astype(np.float32)
            same, moved = [], []
            for _ in range(args.repeats):
                same.append(cpu_per_decision(world, mode, actions, move=False))
                moved.append(cpu_per_decision(world, mode, actions, move=True))
            print(f"{mode:<12}{' '.join(f'{v:.2f}' for v in same):>26}"
                  f"{' '.join(f'{v:.2f}' for v in moved):>20}")
    finally:
        os.sched_setaffinity(0, cpus)


if __name__ == "__main__":
    main()
