"""Conformance with the real Gymnasium (1.3: the user's copy or ../shared/pydeps, conftest.py):
its own check_env on every registered id (keepaway's and team play's included) with warnings as
errors, gymnasium.make and make_vec, its wrappers, seeding of np_random and the spaces, finite
bounds, and pitch.VectorEnv as a gymnasium.vector.VectorEnv."""

import inspect
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from gymnasium.wrappers import (FlattenObservation, NormalizeObservation, RecordEpisodeStatistics,
                                RescaleAction, TimeLimit)

import pitch

pytestmark = pytest.mark.filterwarnings("error")  # any warning of Gymnasium's fails a test

IDS = pitch.GYMNASIUM_IDS
CONTINUOUS_IDS = [i for i in IDS if i.endswith("Continuous-v0")]


def test_every_shipped_world_is_registered():
    expected = {f"pitch/{n}-v0" for n in pitch.WORLDS}
    expected |= {f"pitch/{n}Continuous-v0" for n in pitch.envs.CONTINUOUS_WORLDS}
    expected |= {f"pitch/{n}-v0" for n in pitch.KEEPAWAY_WORLDS}
    expected |= {f"pitch/{n}-v0" for n in pitch.PARALLEL_WORLDS}  # the home team as one agent
    assert set(IDS) == expected
    assert {"pitch/Keepaway3v2-v0", "pitch/Keepaway4v3-v0", "pitch/Keepaway5v4-v0",
            "pitch/Keepaway3v2Fast-v0", "pitch/Confrontation3v3-v0"} <= set(IDS)
    assert all(i in gym.registry for i in IDS)


def test_pitch_uses_gymnasiums_classes():
    assert pitch.Box is gym.spaces.Box and pitch.Discrete is gym.spaces.Discrete
    assert issubclass(pitch.Env, gym.Env)
    assert issubclass(pitch.VectorEnv, gym.vector.VectorEnv)
    assert pitch.VectorEnv.metadata["autoreset_mode"] is gym.vector.AutoresetMode.NEXT_STEP


def test_reset_and_step_have_gymnasiums_signatures():
    env = pitch.make("CliffWalking")
    reset = inspect.signature(env.reset).parameters
    assert list(reset) == ["seed", "options"]
    assert all(p.kind is inspect.Parameter.KEYWORD_ONLY and p.default is None
               for p in reset.values())
    assert list(inspect.signature(env.step).parameters) == ["action"]


@pytest.mark.parametrize("env_id", IDS)
def test_check_env_passes_without_warnings(env_id):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a warning of the checker fails the test
        env = gym.make(env_id)
        check_env(env.unwrapped)
        env.close()


@pytest.mark.parametrize("env_id", IDS)
def test_network_ready_spaces_by_default(env_id):
    env = gym.make(env_id)
    obs_space = env.observation_space
    if isinstance(obs_space, gym.spaces.Discrete):
        assert obs_space.n <= 1_000_000
    elif isinstance(obs_space, gym.spaces.Box) and isinstance(env.action_space,
                                                              gym.spaces.Discrete):
        assert env_id.startswith("pitch/Keepaway")  # keepaway: normalised variables
        assert obs_space.is_bounded("both")
        assert np.all(obs_space.low == 0) and np.all(obs_space.high == 1)
    elif isinstance(obs_space, gym.spaces.Box):
        assert obs_space.is_bounded("both")
        assert np.all(obs_space.low == -1) and np.all(obs_space.high == 1)
        assert env.action_space == gym.spaces.Box(-1.0, 1.0, (2,), np.float32)
    else:
        assert isinstance(obs_space, gym.spaces.MultiDiscrete)
    obs, _ = env.reset(seed=5)
    assert obs in obs_space
    env.action_space.seed(5)
    for _ in range(30):
        obs, _, terminated, truncated, _ = env.step(env.action_space.sample())
        assert obs in obs_space
        if terminated or truncated:
            obs, _ = env.reset()


def test_flat_index_is_one_keyword_away():
    env = gym.make("pitch/BallFinding1602-v0", observation="index")
    assert env.observation_space == gym.spaces.Discrete(1602 * 1602)
    coords = gym.make("pitch/BallFinding1602-v0")
    assert coords.observation_space == gym.spaces.MultiDiscrete([1602, 1602])
    a, _ = env.reset(seed=3)
    c, _ = coords.reset(seed=3)
    assert a == c[0] * 1602 + c[1]
    for action in [1, 4, 4, 2]:
        a = env.step(action)[0]
        c = coords.step(action)[0]
        assert a == c[0] * 1602 + c[1]


def test_gridworld_coordinates_are_row_and_col():
    env = gym.make("pitch/CliffWalking-v0")
    index = pitch.make("CliffWalking")
    cols = int(env.observation_space.nvec[1])
    c, _ = env.reset(seed=0)
    i, _ = index.reset(seed=0)
    assert i == c[0] * cols + c[1]


def test_world_observations_have_finite_bounds():
    env = pitch.make("ShootVsKeeper", mode="continuous", observation="world")
    assert env.observation_space.is_bounded("both")
    low, high = env.observation_bounds
    assert high[5] == pytest.approx(2 * 1.5 / 0.065)  # turning in place at full wheel speed


@pytest.mark.parametrize("env_id", ["pitch/BallFinding402-v0", "pitch/ShootVsKeeperContinuous-v0",
                                    "pitch/Keepaway3v2-v0"])
def test_seeding(env_id):
    env = gym.make(env_id)
    env.reset(seed=11)
    assert env.unwrapped._np_random is not None
    first = env.unwrapped.np_random.integers(1 << 30)
    env.reset(seed=11)
    assert env.unwrapped.np_random.integers(1 << 30) == first
    env.reset(seed=12)
    assert env.unwrapped.np_random.integers(1 << 30) != first
    env.action_space.seed(4)
    actions = [env.action_space.sample() for _ in range(20)]
    env.action_space.seed(4)
    assert all(np.array_equal(a, env.action_space.sample()) for a in actions)

    def rollout(seed):
        obs, _ = env.reset(seed=seed)
        out = [np.asarray(obs).tobytes()]
        for a in actions:
            obs, r, terminated, truncated, _ = env.step(a)
            out.append((np.asarray(obs).tobytes(), r))
            if terminated or truncated:
                break
        return out

    assert rollout(7) == rollout(7)


def test_random_placements_differ_between_seeds():
    env = gym.make("pitch/BallFinding402Continuous-v0", experiment__agent__start="random",
                   experiment__ball__position="random")
    starts = {env.reset(seed=s)[0].tobytes() for s in range(5)}
    assert len(starts) == 5


def test_wrappers_on_a_continuous_env():
    env = gym.make("pitch/BallFinding402Continuous-v0", max_episode_steps=40)
    assert isinstance(env, TimeLimit)
    env = RescaleAction(env, min_action=np.zeros(2, np.float32), max_action=np.ones(2, np.float32))
    env = NormalizeObservation(env)
    env = RecordEpisodeStatistics(env)
    env.reset(seed=1)
    env.action_space.seed(1)
    for t in range(1, 41):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert obs.shape == env.observation_space.shape and np.all(np.isfinite(obs))
        if terminated or truncated:
            break
    assert terminated or (truncated and t == 40)
    assert info["episode"]["l"] == t


def test_flatten_observation_on_coordinates():
    env = FlattenObservation(gym.make("pitch/BallFinding402-v0"))
    assert env.observation_space.shape == (2 * 402,)
    obs, _ = env.reset(seed=2)
    assert obs.sum() == 2 and obs in env.observation_space


@pytest.mark.parametrize("env_id", ["pitch/BallFinding402-v0", "pitch/ShootVsKeeperContinuous-v0"])
def test_make_vec_sync_matches_pitch_vector_env(env_id):
    sync = gym.make_vec(env_id, num_envs=3, vectorization_mode="sync")
    ours = gym.make_vec(env_id, num_envs=3, vectorization_mode="vector_entry_point")
    assert isinstance(sync, gym.vector.SyncVectorEnv) and isinstance(ours, pitch.VectorEnv)
    assert sync.single_observation_space == ours.single_observation_space
    assert sync.observation_space == ours.observation_space
    assert sync.action_space == ours.action_space
    # SyncVectorEnv seeds env i with seed + i, as pitch.VectorEnv does.
    a, _ = sync.reset(seed=9)
    b, _ = ours.reset(seed=9)
    assert np.array_equal(a, b)
    sync.action_space.seed(9)
    for _ in range(40):
        actions = sync.action_space.sample()
        a, ra, ta, ua, _ = sync.step(actions)
        b, rb, tb, ub, _ = ours.step(actions)
        assert np.array_equal(a, b) and np.array_equal(ra, rb)
        assert np.array_equal(ta, tb) and np.array_equal(ua, ub)


def test_vector_env_episode_statistics_match_gymnasiums_wrapper():
    kw = dict(experiment__agent__start="random", experiment__ball__position="random")
    ours = pitch.VectorEnv("BallFinding402", num_envs=4, seed=0, episode_statistics=True, **kw)
    ref = gym.wrappers.vector.RecordEpisodeStatistics(
        pitch.VectorEnv("BallFinding402", num_envs=4, seed=0, **kw))
    ours.reset(seed=0)
    ref.reset(seed=0)
    ours.action_space.seed(0)
    ended = 0
    for _ in range(300):
        actions = ours.action_space.sample()
        _, _, term, trunc, info = ours.step(actions)
        _, _, _, _, ref_info = ref.step(actions)
        assert ("episode" in info) == (term | trunc).any() == ("episode" in ref_info)
        assert "_success" in ref_info and ref_info["success"] is not None
        if "episode" in info:
            ended += int(info["_episode"].sum())
            assert np.array_equal(info["_episode"], ref_info["_episode"])
            assert np.array_equal(info["episode"]["r"], ref_info["episode"]["r"])
            assert np.array_equal(info["episode"]["l"], ref_info["episode"]["l"])
        assert info["_success"].all()
    assert ended > 0


def test_vector_env_render_and_seeding():
    venv = pitch.VectorEnv("BallFinding402", num_envs=2, render_mode="rgb_array")
    venv.reset(seed=3)
    assert venv.np_random is not None
    frames = venv.render()
    assert len(frames) == 2 and frames[0].shape == (560, 800, 3) and frames[0].dtype == np.uint8
    venv.close()
    assert venv.closed


def test_keepaway_through_gymnasiums_wrappers_and_sync_vector_env():
    env = RecordEpisodeStatistics(NormalizeObservation(gym.make("pitch/Keepaway3v2-v0")))
    env.reset(seed=3)
    env.action_space.seed(3)
    total = 0.0
    while True:
        _, reward, terminated, truncated, info = env.step(env.action_space.sample())
        total += reward
        if terminated or truncated:
            break
    assert info["episode"]["r"] == pytest.approx(total) and info["episode"]["l"] >= 1
    venv = gym.make_vec("pitch/Keepaway3v2-v0", num_envs=2, vectorization_mode="sync")
    obs, _ = venv.reset(seed=5)
    assert obs.shape == (2, 14) and obs in venv.observation_space
    solo = gym.make("pitch/Keepaway3v2-v0")
    assert np.array_equal(obs[1], solo.reset(seed=6)[0])  # env i gets seed + i
    for _ in range(20):
        obs, _, _, _, _ = venv.step(venv.action_space.sample())
        assert obs in venv.observation_space


@pytest.mark.parametrize("env_id", IDS)
def test_first_hour_on_every_id(env_id):
    """A user's first hour on every id, no workaround and no warning: make, the wrappers a
    learner puts on (TimeLimit, RecordEpisodeStatistics, FlattenObservation, for Box
    observations NormalizeObservation, for Box actions RescaleAction), random steps through
    them; make_vec with the id's own vector entry point and with "sync", each under
    Gymnasium's vector RecordEpisodeStatistics, until an episode's statistics come back."""
    env = RecordEpisodeStatistics(TimeLimit(gym.make(env_id), max_episode_steps=4))
    env = FlattenObservation(env)
    if isinstance(env.observation_space, gym.spaces.Box):
        env = NormalizeObservation(env)
    if isinstance(env.action_space, gym.spaces.Box):
        low = np.full(env.action_space.shape, -1, np.float32)
        env = RescaleAction(env, min_action=low, max_action=-low)
    env.action_space.seed(0)
    obs, _ = env.reset(seed=0)
    assert obs.shape == env.observation_space.shape and np.all(np.isfinite(obs))
    episodes = 0
    for _ in range(12):
        obs, _, term, trunc, info = env.step(env.action_space.sample())
        if term or trunc:
            assert info["episode"]["l"] <= 4
            episodes += 1
            env.reset()
    assert episodes >= 3
    for mode in (None, "sync"):
        venv = gym.wrappers.vector.RecordEpisodeStatistics(
            gym.make_vec(env_id, num_envs=2) if mode is None else
            gym.make_vec(env_id, num_envs=2, vectorization_mode="sync",
                         wrappers=[lambda e: TimeLimit(e, max_episode_steps=4)]))
        venv.action_space.seed(1)
        venv.reset(seed=1)
        if mode is None:  # episodes are longer than a test: the batch's shapes and bounds
            obs, reward, term, trunc, _ = venv.step(venv.action_space.sample())
            assert venv.observation_space.contains(obs) and reward.shape == term.shape == (2,)
            venv.close()
            continue
        seen = False
        for _ in range(12):
            _, _, _, _, info = venv.step(venv.action_space.sample())
            seen = seen or "episode" in info
        assert seen, f"{env_id}: no episode statistics from make_vec({mode!r})"
        venv.close()
