"""pitch.registration: registers the shipped worlds with Gymnasium when it is
importable (nothing otherwise), with network-ready observations by default:
"pitch/BallFinding1602-v0" (discrete: the state as coordinates, MultiDiscrete, where the kind
has them, else the index), "pitch/BallFinding1602Continuous-v0" (egocentric Box in [-1, 1],
wheel speeds in [-1, 1]), "pitch/Keepaway3v2-v0" (the keeper with the ball, pitch.KeepawayEnv:
normalised state variables in a Box(0, 1), Discrete(keepers)), "pitch/Confrontation2v2-v0" (the
home team as one agent, pitch.TeamEnv: every robot's coordinates and macro-action,
MultiDiscrete). observation="index" (a keyword of gymnasium.make) gives the flat index for
tabular learners. Each ball-finding, shooting and gridworld id also has pitch.VectorEnv as its
vector entry point (gymnasium.make_vec(id, num_envs, vectorization_mode="vector_entry_point")).
"""

from .envs import CONTINUOUS_WORLDS, KEEPAWAY_WORLDS, PARALLEL_WORLDS, WORLDS, world_path

#: The observation each discrete id gives by default (shooting's states have no coordinates).
_DISCRETE_OBSERVATION = {"ShootVsKeeper": "index"}


def registered_worlds():
    """(id, kwargs of pitch.make) of every registered environment."""
    entries = [(f"pitch/{name}-v0",
                {"world": world_path(name),
                 "observation": _DISCRETE_OBSERVATION.get(name, "coordinates")})
               for name in WORLDS]
    entries += [(f"pitch/{name}Continuous-v0",
                 {"world": world_path(name), "mode": "continuous", "observation": "egocentric"})
                for name in CONTINUOUS_WORLDS]
    entries += [(f"pitch/{name}-v0", {"world": world_path(name)}) for name in KEEPAWAY_WORLDS]
    entries += [(f"pitch/{name}-v0", {"world": world_path(name)}) for name in PARALLEL_WORLDS]
    return entries


def _entry_points(env_id):
    """(entry point, vector entry point or None) of a registered id."""
    if any(env_id == f"pitch/{name}-v0" for name in KEEPAWAY_WORLDS):
        return "pitch.keepaway:KeepawayEnv", None
    if any(env_id == f"pitch/{name}-v0" for name in PARALLEL_WORLDS):
        return "pitch.team:TeamEnv", None
    return "pitch.envs:Env", "pitch.envs:VectorEnv"


def register():
    """Registers registered_worlds() with Gymnasium; returns the ids (empty without it)."""
    try:
        import gymnasium
    except ImportError:
        return []
    ids = []
    for env_id, kwargs in registered_worlds():
        if env_id not in gymnasium.registry:
            entry, vector_entry = _entry_points(env_id)
            gymnasium.register(id=env_id, entry_point=entry, vector_entry_point=vector_entry,
                               kwargs=kwargs)
        ids.append(env_id)
    return ids
