"""Every shipped world has an environment id, and every experiment kind an entry in the
environment table (tools/python/env_table.h): worlds/*.yaml listed from the source tree, each
either registered with Gymnasium (and, when it has several agents, a name of pitch.parallel_env)
or in pitch.UNREGISTERED_WORLDS with its reason; the table has one entry per kind of the run
engine, each making an environment or saying where the kind lives; and no other file of
tools/python names an experiment kind."""

import glob
import os

import gymnasium as gym
import pytest

import pitch
from pitch import _pitch

MULTI_AGENT_KINDS = {"confrontation", "keepaway"}


def shipped_worlds(source_dir):
    """Every world file under worlds/ (the sweep files in worlds/sweeps are not worlds)."""
    root = os.path.join(source_dir, "worlds")
    files = glob.glob(os.path.join(root, "**", "*.yaml"), recursive=True)
    return sorted(os.path.relpath(f, source_dir) for f in files
                  if os.path.relpath(f, root).split(os.sep)[0] != "sweeps")


def test_the_listing_finds_the_shipped_worlds(source_dir):
    worlds = shipped_worlds(source_dir)
    assert "worlds/keepaway_5v4.yaml" in worlds and "worlds/gridworld/cliff.yaml" in worlds
    assert len(worlds) >= 12


def test_every_shipped_world_has_an_id_or_a_reason(source_dir):
    registered = {}
    for env_id in pitch.GYMNASIUM_IDS:
        world = gym.spec(env_id).kwargs["world"]
        registered.setdefault(os.path.normpath(world), []).append(env_id)
    parallel = {os.path.normpath(pitch.world_path(n)): n for n in pitch.PARALLEL_ENV_WORLDS}
    for rel in shipped_worlds(source_dir):
        path = os.path.normpath(os.path.join(source_dir, rel))
        kind = _pitch.world_kind(path)
        if rel in pitch.UNREGISTERED_WORLDS:
            assert kind == "none" and pitch.UNREGISTERED_WORLDS[rel], rel
            assert path not in registered
            continue
        assert path in registered, f"{rel} ({kind}) has no Gymnasium id"
        for env_id in registered[path]:
            assert gym.spec(env_id).entry_point.startswith("pitch."), env_id
        if kind in MULTI_AGENT_KINDS:
            assert path in parallel, f"{rel} ({kind}) has no pitch.parallel_env name"
            env = pitch.parallel_env(parallel[path])
            assert len(env.possible_agents) >= 2
    assert set(pitch.UNREGISTERED_WORLDS) <= set(shipped_worlds(source_dir))


def test_the_table_has_one_entry_per_kind():
    table = _pitch.environment_table()
    assert [row["kind"] for row in table] == _pitch.experiment_kinds()
    for row in table:
        makes = row["single_agent"] or row["multi_agent"] or row["keepaway"]
        assert makes == bool(row["python"]), row
        assert row["elsewhere"], row  # what a refused entry point says
        if not makes:
            assert row["kind"] == "none"  # the only kind that is not an environment
    by_kind = {row["kind"]: row for row in table}
    assert by_kind["confrontation"]["multi_agent"] and not by_kind["confrontation"]["single_agent"]
    assert by_kind["keepaway"]["keepaway"]
    assert all(by_kind[k]["single_agent"] for k in ("gridworld", "ball_finding", "shoot"))


@pytest.mark.parametrize("rel,entry,message", [
    ("worlds/confrontation_2v2.yaml", pitch.Env, "confrontation has several agents: use "
                                                 "pitch.parallel_env"),
    ("worlds/msrs_field.yaml", pitch.Env, "the world has no experiment"),
    ("worlds/ball_finding_402.yaml", pitch.KeepawayEnv, "ball_finding has one agent"),
    ("worlds/keepaway_3v2.yaml", pitch.ParallelEnv, "keepaway has its own environments: use pitch.KeepawayEnv"),
])
def test_refusals_say_where_the_kind_lives(source_dir, rel, entry, message):
    with pytest.raises(pitch.ConfigError, match=message):
        entry(os.path.join(source_dir, rel))


def test_only_the_table_names_an_experiment_kind(source_dir):
    sources = glob.glob(os.path.join(source_dir, "tools", "python", "*.[ch]*"))
    naming = sorted(os.path.basename(f) for f in sources
                    if "ExperimentKind" in open(f, encoding="utf-8").read())
    assert naming == ["env_table.cpp"]  # its header offers the makers without naming a kind
