"""pitch.registration: registers the shipped worlds with Gymnasium (gymnasium.make(
"pitch/BallFinding1602-v0"), and the continuous mode as "pitch/BallFinding1602Continuous-v0")
when the gymnasium package is importable; nothing otherwise."""

from .envs import CONTINUOUS_WORLDS, WORLDS, world_path


def register():
    """Registers every pitch.WORLDS entry as pitch/<Name>-v0 and every CONTINUOUS_WORLDS entry
    also as pitch/<Name>Continuous-v0 (mode="continuous"); returns the ids (empty without
    gymnasium)."""
    try:
        import gymnasium
    except ImportError:
        return []
    entries = [(f"pitch/{name}-v0", {"world": world_path(name)}) for name in WORLDS]
    entries += [(f"pitch/{name}Continuous-v0", {"world": world_path(name), "mode": "continuous"})
                for name in CONTINUOUS_WORLDS]
    ids = []
    for env_id, kwargs in entries:
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point="pitch.envs:Env", kwargs=kwargs)
        ids.append(env_id)
    return ids
