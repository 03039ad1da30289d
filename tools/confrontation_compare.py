#!/usr/bin/env python3
"""SARSA vs optimized SARSA over seeds (docs/confrontation.md).

Trains `pitch train WORLD --algo A --seed S` for both algorithms and every seed (two at a time),
then prints, at each evaluation point of summary.json's curve, the mean and 95% confidence
interval (Student t over seeds) of the home and away possession and steal ratios.

usage: confrontation_compare.py PITCH WORLD OUT_DIR [--seeds 10] [--jobs 2] [--set k=v ...]
"""
import argparse, json, math, os, subprocess, sys, time
from concurrent.futures import ThreadPoolExecutor

T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306,
       9: 2.262, 10: 2.228, 11: 2.201, 12: 2.179, 13: 2.160, 14: 2.145, 15: 2.131, 19: 2.093,
       29: 2.045}


def ci(xs):
    n = len(xs)
    m = sum(xs) / n
    if n < 2:
        return m, 0.0
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    t = T95.get(n - 1, 1.96 if n > 30 else T95[max(k for k in T95 if k <= n - 1)])
    return m, t * sd / math.sqrt(n)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("pitch"); p.add_argument("world"); p.add_argument("out")
    p.add_argument("--seeds", type=int, default=10); p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--set", action="append", default=[])
    a = p.parse_args()
    algos = ["sarsa", "optimized-sarsa"]
    runs = [(al, s) for s in range(1, a.seeds + 1) for al in algos]
    def train(run):
        al, s = run
        d = os.path.join(a.out, f"{al}-{s}")
        cmd = [a.pitch, "train", a.world, "--algo", al, "--seed", str(s), "--out", d, "--quiet"]
        for kv in a.set:
            cmd += ["--set", kv]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        return json.load(open(os.path.join(d, "summary.json")))
    t0 = time.time()
    with ThreadPoolExecutor(a.jobs) as pool:
        results = list(pool.map(train, runs))
    wall = time.time() - t0
    by = {al: [r for (alg, _), r in zip(runs, results) if alg == al] for al in algos}
    keys = ["possession_ratio_home", "possession_ratio_away", "steal_ratio_home", "steal_ratio_away"]
    print(f"# {a.world}, {a.seeds} seeds per algorithm, wall {wall:.1f} s with {a.jobs} jobs")
    print("| episode | algo | " + " | ".join(keys) + " |")
    print("|---|---|" + "---|" * len(keys))
    points = len(by[algos[0]][0]["curve"])
    for i in range(points):
        for al in algos:
            ep = by[al][0]["curve"][i]["episode"]
            cells = []
            for k in keys:
                m, h = ci([r["curve"][i][k] for r in by[al]])
                cells.append(f"{m:.3f} ± {h:.3f}")
            print(f"| {ep} | {al} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    sys.exit(main())
