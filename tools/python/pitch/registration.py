"""pitch.registration: registers the shipped single-agent worlds with Gymnasium when it is
importable (nothing otherwise), with network-ready observations by default:
"pitch/BallFinding1602-v0" (discrete: the state as coordinates, MultiDiscrete, where the kind
has them, else the index), "pitch/BallFinding1602Continuous-v0" (egocentric Box in [-1, 1],
wheel speeds in [-1, 1]). observation="index" (a keyword of gymnasium.make) gives the flat index
for tabular learners. Each id also has pitch.VectorEnv as its vector entry point
(gymnasium.make_vec(id, num_envs, vectorization_mode="vector_entry_point"))."""

from .envs import CONTINUOUS_WORLDS, WORLDS, world_path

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
    return entries


def register():
    """Registers registered_worlds() with Gymnasium; returns the ids (empty without it)."""
    try:
        import gymnasium
    except ImportError:
        return []
    ids = []
    for env_id, kwargs in registered_worlds():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point="pitch.envs:Env",
                               vector_entry_point="pitch.envs:VectorEnv", kwargs=kwargs)
        ids.append(env_id)
    return ids
