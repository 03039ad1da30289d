"""pitch.registration: registers the shipped worlds with Gymnasium (gymnasium.make(
"pitch/BallFinding1602-v0")) when the gymnasium package is importable; nothing otherwise."""

from .envs import WORLDS, world_path


def register():
    """Registers every pitch.WORLDS entry as pitch/<Name>-v0; returns the ids (empty without
    gymnasium)."""
    try:
        import gymnasium
    except ImportError:
        return []
    ids = []
    for name in WORLDS:
        env_id = f"pitch/{name}-v0"
        if env_id not in gymnasium.registry:  # pragma: no cover - needs gymnasium
            gymnasium.register(id=env_id, entry_point="pitch.envs:Env",
                               kwargs={"world": world_path(name)})
        ids.append(env_id)
    return ids
