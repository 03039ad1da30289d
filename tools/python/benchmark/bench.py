#!/usr/bin/env python3
"""pitch Python benchmark: prints, side by side in one run,
  1. a single env's step() from Python against the plain C++ loop over the same env and actions
     (ball finding on 402 areas in both modes, and cliff walking, whose C++ step is tiny: the
     binding's own overhead shows there), in microseconds per step;
  2. VectorEnv with 64 ball-finding envs on 1 and 2 threads, in decisions per second, in
     alternating runs: each run's ratio (2 threads / 1 thread), CPU microseconds per decision
     and the cores it got (CPU seconds / wall seconds), then the median and range of the ratio
     and of the CPU cost 2 threads / 1 thread over the runs; the discrete mode, then the
     continuous one (6 physics steps per decision). The plain C++ loop over the same 64 envs on
     one thread is the reference rate.
Section 1's figures: the best of `--repeats` runs (a shared machine is noisy; the best run is
the least disturbed). Usage: PYTHONPATH=build/release/tools/python /usr/bin/python3 tools/python/benchmark/bench.py
"""

import argparse
import os
import time

import numpy as np

import pitch
from pitch import _pitch


def best(fn, repeats):
    return min(fn() for _ in range(repeats))


def best_with_cpu(fn, repeats):
    """(best wall seconds, CPU seconds / wall seconds of that run): how many cores the process
    actually got, which a loaded machine caps below the threads asked for."""
    runs = []
    for _ in range(repeats):
        c0, w0 = time.process_time(), time.perf_counter()
        wall = fn()
        runs.append((wall, (time.process_time() - c0) / (time.perf_counter() - w0)))
    return min(runs)


def timed(fn):
    """(wall seconds, CPU seconds of the process) of one call of fn."""
    c0, w0 = time.process_time(), time.perf_counter()
    fn()
    return time.perf_counter() - w0, time.process_time() - c0


def python_single(path, actions, seed, mode):
    env = pitch.make(path, seed=seed, mode=mode)
    acts = [int(a) for a in actions] if mode == "discrete" else list(actions)

    def run():
        env.reset(seed=seed)
        done = False
        step, reset = env.step, env.reset
        t0 = time.perf_counter()
        for a in acts:
            if done:
                reset()
                done = False
                continue
            _, _, term, trunc, _ = step(a)
            done = term or trunc
        return time.perf_counter() - t0

    return run


def vector(path, actions, threads, seed, mode):
    venv = pitch.VectorEnv(path, num_envs=actions.shape[1], num_threads=threads, seed=seed,
                           mode=mode)

    def run():
        t0 = time.perf_counter()
        venv.reset(seed=seed)
        for row in actions:
            venv.step(row)
        return time.perf_counter() - t0

    return run


def actions_for(rng, mode, shape):
    """Random macro-actions, or random wheel speeds (float32 in [-1, 1]: fractions of max_wheel_speed)."""
    if mode == "discrete":
        return rng.integers(0, 5, size=shape)
    return rng.uniform(-1.0, 1.0, size=shape + (2,)).astype(np.float32)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20000, help="single-env steps (ball finding)")
    ap.add_argument("--vector-steps", type=int, default=300, help="VectorEnv steps of 64 envs")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    src = pitch.envs.SOURCE_DIR
    print(f"pitch benchmark: best of {args.repeats} runs, {os.cpu_count()} CPUs (shared machine: "
          "figures vary from run to run)")

    print("\n1. single env, microseconds per step (same env, same actions)")
    print(f"{'env':<34}{'C++ loop':>12}{'Python step()':>16}{'overhead':>12}")
    bf402 = os.path.join(src, "worlds/ball_finding_402.yaml")
    cliff = os.path.join(src, "worlds/gridworld/cliff.yaml")
    for name, path, mode, steps in (
            ("BallFinding402", bf402, "discrete", args.steps),
            ("BallFinding402 continuous", bf402, "continuous", args.steps),
            ("CliffWalking", cliff, "discrete", args.steps * 20)):
        if mode == "discrete":
            actions = rng.integers(0, pitch.make(path).num_actions, size=steps)
            loop_actions = actions.reshape(-1, 1)
        else:
            actions = actions_for(rng, mode, (steps,))
            loop_actions = actions.reshape(-1, 1, 2)
        cpp = best(lambda: _pitch.cpp_loop_seconds(path, loop_actions, args.seed, mode=mode),
                   args.repeats)
        py = best(python_single(path, actions, args.seed, mode), args.repeats)
        c_us, p_us = cpp / steps * 1e6, py / steps * 1e6
        print(f"{name:<34}{c_us:>12.3f}{p_us:>16.3f}{p_us - c_us:>12.3f}")

    for mode in ("discrete", "continuous"):
        print(f"\n2{'ab'[mode == 'continuous']}. 64 BallFinding402 envs, {mode} mode")
        actions = actions_for(rng, mode, (args.vector_steps, 64))
        decisions = args.vector_steps * 64
        wall, cores = best_with_cpu(
            lambda: _pitch.cpp_loop_seconds(bf402, actions, args.seed, mode=mode), args.repeats)
        cpp = decisions / wall
        print(f"C++ loop, 1 thread: {cpp:,.0f} decisions/s (cores used {cores:.2f})")
        one = vector(bf402, actions, 1, args.seed, mode)
        two = vector(bf402, actions, 2, args.seed, mode)
        # The 1- and 2-thread runs alternate, so each pair sees about the same load; the ratio
        # of each pair, and CPU time per decision (which a loaded machine inflates far less than
        # wall time: equal CPU per decision on 1 and 2 threads means no cost of running in
        # parallel, and 2 threads then reach about 2x wherever two cores are free).
        rows = []
        for _ in range(args.repeats):
            w1, c1 = timed(one)
            w2, c2 = timed(two)
            rows.append((w1 / w2, c1 / decisions * 1e6, c2 / decisions * 1e6, c1 / w1, c2 / w2,
                         decisions / w1, decisions / w2))
        print(f"{'run':<5}{'1 thread/s':>12}{'2 threads/s':>13}{'ratio':>8}"
              f"{'CPU us/dec 1t':>15}{'2t':>7}{'cores 1t':>10}{'2t':>6}")
        for k, (ratio, cpu1, cpu2, cores1, cores2, r1, r2) in enumerate(rows, 1):
            print(f"{k:<5}{r1:>12,.0f}{r2:>13,.0f}{ratio:>7.2f}x{cpu1:>15.2f}{cpu2:>7.2f}"
                  f"{cores1:>10.2f}{cores2:>6.2f}")
        ratios = sorted(r[0] for r in rows)
        cpu = sorted(r[2] / r[1] for r in rows)
        print(f"ratio 2/1 threads: median {np.median(ratios):.2f}x (range {ratios[0]:.2f}-"
              f"{ratios[-1]:.2f}); CPU per decision 2t/1t: median {np.median(cpu):.2f} (range "
              f"{cpu[0]:.2f}-{cpu[-1]:.2f})")


if __name__ == "__main__":
    main()
