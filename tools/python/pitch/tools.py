"""pitch.tools: `pitch simulate`, `pitch sweep`, `pitch eval` and `pitch report` as functions,
over the requests the CLI makes (tools/runs/request.h: runs::plan_simulate,
runs::run_sweep_request, runs::run_evaluate) and report::write_report: the same directories and
files as the CLI; the figures come back as dicts."""

import json
import os

from . import _pitch
from .envs import world_path


def simulate(world, *, seconds=10.0, drive="chase", format="csv", every=1, out=None, seed=None,
             overrides=None, **kwargs):
    """pitch simulate WORLD: the physics with scripted drivers (idle, random, chase) for
    `seconds`; writes the run directory (default runs/<world>-simulate-<seed>) and returns its
    figures: dir, snapshots, seed, random, physics_steps, seconds, goals [home, away], faults,
    snapshots_written, final_hash (the hex state hash the CLI prints last). A seed for a run
    without randomness is refused, as by the CLI."""
    return json.loads(_pitch.simulate(world_path(world), seconds=seconds, drive=drive,
                                      format=format, every=every,
                                      out="" if out is None else os.fspath(out), seed=seed,
                                      overrides=overrides, **kwargs))


def sweep(sweep_file, *, out=None, jobs=0, resume=False, log=None):
    """pitch sweep SWEEP.yaml: trains every (configuration, seed) job on `jobs` threads (0: the
    cores) into `out` (default runs/sweep-<name>) and writes index.json; returns dir, total,
    ran, skipped, failed, wall_seconds. `log`: a callable receiving the CLI's progress lines."""
    return json.loads(_pitch.sweep(os.fspath(sweep_file), out="" if out is None else os.fspath(out),
                                   jobs=jobs, resume=resume, log=log))


def eval(run, *, placements=0, seed=1, out=None):  # noqa: A001 (the CLI's name)
    """pitch eval RUN: follows the run's greedy policy (and, with `placements` K, from K seeded
    random placements or kick-offs) with its kind's evaluator, writes eval.json (into the run,
    or into `out`, an eval directory of its own) and returns its content as a dict, with the
    CLI's printed lines under "report" and the file under "written". `run`: a directory or a
    Run. Ctrl-C ends the placements early: KeyboardInterrupt, nothing written."""
    path = run.path if hasattr(run, "path") and not isinstance(run, (str, os.PathLike)) else run
    result, lines, written = _pitch.eval(os.fspath(path), placements=placements, seed=seed,
                                         out="" if out is None else os.fspath(out))
    figures = json.loads(result)
    figures["report"] = lines
    figures["written"] = written
    return figures


def report(*inputs, out):
    """pitch report RUN_OR_SWEEP... --out DIR: writes report.md, report.html, report.json and
    images/ into `out`; returns report.json as a dict."""
    if not inputs:
        raise TypeError("report(): at least one run or sweep directory")
    return json.loads(_pitch.report([os.fspath(i) for i in inputs], out=os.fspath(out)))
