"""The continuous mode (mode="continuous"): float32 observations (observation="world": poses and
velocities; "egocentric", the default: the robot's view, normalised), two wheel speeds in
[-1, 1] (fractions of max_wheel_speed) held for steps_per_action physics steps, on the same C++
environments as the discrete mode. The checker on every physics single-agent env, the spaces'
shapes and bounds from the world, the physics of a constant wheel-speed action, the rewards and
ends of the discrete mode, and the vector env (env i equals a single env seeded S + i)."""

import math

import numpy as np
import pytest

import pitch
from conftest import world
from env_checker import check_env, episode, key

# Observation layout of observation="world" (docs/python.md): per robot x, y, heading, vx, vy,
# omega; then the ball.
X, Y, HEADING, VX, VY, OMEGA = range(6)
V_MAX = 1.5  # the shipped robots' max_wheel_speed, m/s: action 1.0
WORLD = {"mode": "continuous", "observation": "world"}


def chase(v=1.0, ball=6):
    """Drives toward the ball (observation entries ball, ball + 1) at forward speed up to v,
    slowing down near it; turns at omega = 2 turn / wheel_base, about half the heading error per
    0.1 s decision."""

    def policy(obs):
        dx, dy = obs[ball] - obs[X], obs[ball + 1] - obs[Y]
        err = (math.atan2(dy, dx) - obs[HEADING] + math.pi) % (2 * math.pi) - math.pi
        fwd = v * min(1.0, 2 * math.hypot(dx, dy)) * max(0.0, math.cos(err))
        turn = float(np.clip(0.15 * err, -0.3, 0.3))
        return np.clip(np.array([fwd - turn, fwd + turn], np.float32) / V_MAX, -1.0, 1.0)

    return policy


def forward(v=1.0):
    return lambda obs: np.array([v, v], np.float32)


@pytest.mark.parametrize("rel", ["ball_finding_402.yaml", "ball_finding_1602.yaml"])
def test_ball_finding_passes_the_checker(rel):
    env = pitch.make(world(rel), **WORLD, experiment__max_decisions=60)
    assert env.mode == "continuous" and env.steps_per_action == 6  # epoch.stay 0.1 s at 60 Hz
    check_env(env, random=False, policy=chase(), max_steps=60)
    env = pitch.make(world(rel), **WORLD, experiment__agent__start="random",
                     experiment__ball__position="random", experiment__max_decisions=200)
    check_env(env, random=True, policy=chase())


def test_shoot_passes_the_checker():
    env = pitch.make(world("shoot_vs_keeper.yaml"), **WORLD)
    assert env.observation_space.shape == (16,)  # attacker, keeper, ball
    check_env(env, random=True, policy=forward(), max_steps=30)


def test_spaces_follow_the_world():
    env = pitch.make("BallFinding402", **WORLD)
    obs_space, act_space = env.observation_space, env.action_space
    assert isinstance(obs_space, pitch.Box) and isinstance(act_space, pitch.Box)
    assert obs_space.shape == (10,) and obs_space.dtype == np.float32
    # Field 4.00 x 2.80 m, goal pockets 0.15 m deep; robots may sink 5 cm into a wall.
    # Angular velocity: turning in place at full wheel speed, 2 max_wheel_speed / wheel_base.
    robot = [2.2, 1.45, math.pi, 20.0, 20.0, 2 * 1.5 / 0.065]
    ball = [2.15, 1.4, 20.0, 20.0]
    assert np.array_equal(obs_space.high, np.array(robot + ball, np.float32))
    assert np.array_equal(obs_space.low, -obs_space.high)
    assert act_space == pitch.Box(-1.0, 1.0, shape=(2,), dtype=np.float32)
    assert env.max_wheel_speed == V_MAX
    slow = pitch.make("BallFinding402", **WORLD, robot__max_wheel_speed=0.8, steps_per_action=3)
    assert slow.action_space == pitch.Box(-1.0, 1.0, shape=(2,), dtype=np.float32)
    assert slow.max_wheel_speed == 0.8 and slow.steps_per_action == 3
    obs, _ = slow.reset()
    assert obs.dtype == np.float32 and obs.shape == (10,)
    assert obs[X] == np.float32(-1.0) and obs[Y] == np.float32(-0.5) and obs[HEADING] == 0.0
    assert np.array_equal(obs[6:8], np.array([1.0, 0.5], np.float32))
    assert not np.any(obs[[VX, VY, OMEGA, 8, 9]])
    slow.step(slow.action_space.high)  # the bounds themselves are inside the space
    slow.step(slow.action_space.low)
    obs, *_ = slow.step(np.ones(2, np.float32))  # 1.0 is max_wheel_speed: 0.8 m/s at most
    assert np.hypot(obs[VX], obs[VY]) <= 0.8 + 1e-6


def test_egocentric_observation():
    """The default continuous observation: the ball and goals in the robot's frame, heading as
    sin/cos, every entry in [-1, 1] (egocentric.h)."""
    env = pitch.make("BallFinding402", mode="continuous")
    assert env.observation == "egocentric" and env.observation_space.shape == (16,)
    assert np.all(env.observation_space.low == -1) and np.all(env.observation_space.high == 1)
    obs, _ = env.reset()  # robot at (-1, -0.5) heading 0, ball at (1, 0.5); range 4.3 m
    r = 4.3
    assert obs[2:4].tolist() == [0.0, 1.0]
    assert obs[7:10] == pytest.approx([2 / r, 1 / r, math.hypot(2, 1) / r], abs=1e-6)
    assert obs[12:16] == pytest.approx([3 / r, 0.5 / r, -1 / r, 0.5 / r], abs=1e-6)
    turned = pitch.make("BallFinding402", mode="continuous",
                        experiment__agent__start=[-1.0, -0.5, math.pi / 2])
    obs, _ = turned.reset()  # facing +y: the ball is 1 m ahead and 2 m to the right
    assert obs[7:9] == pytest.approx([1 / r, -2 / r], abs=1e-6)
    assert pitch.make("ShootVsKeeper", mode="continuous").observation_space.shape == (22,)
    env.action_space.seed(0)
    for _ in range(50):
        obs, *_ = env.step(env.action_space.sample())
        assert obs in env.observation_space

def drive(env, action, decisions):
    obs, _ = env.reset()
    for _ in range(decisions):
        obs, _, terminated, truncated, _ = env.step(np.array(action, np.float32))
        assert not (terminated or truncated)
    return obs


@pytest.mark.parametrize("heading", [0.0, math.pi / 2, -2.5])
def test_equal_wheel_speeds_drive_straight_along_the_heading(heading):
    """1 m/s on both wheels for 1 s: the wheels slew at max_wheel_accel (6 m/s^2, 1/6 s to
    reach 1 m/s), then the robot runs at 1 m/s, along its heading, without turning."""
    env = pitch.make("BallFinding402", **WORLD, experiment__agent__start=[-1.0, -0.5, heading])
    obs = drive(env, [1.0 / V_MAX, 1.0 / V_MAX], 10)  # 10 decisions x 6 steps = 1 s
    travelled = 1.0 * (1.0 - 1.0 / 12.0)  # the ramp costs half its duration
    d = np.array([obs[X] + 1.0, obs[Y] + 0.5])
    along = d @ [math.cos(heading), math.sin(heading)]
    across = d @ [-math.sin(heading), math.cos(heading)]
    assert along == pytest.approx(travelled, rel=0.03)
    assert abs(across) < 0.002
    assert obs[HEADING] == pytest.approx(heading, abs=0.005)
    assert obs[VX] == pytest.approx(math.cos(heading), abs=0.02)
    assert obs[VY] == pytest.approx(math.sin(heading), abs=0.02)
    assert abs(obs[OMEGA]) < 0.01


def test_opposite_wheel_speeds_turn_in_place():
    """-0.3 / +0.3 m/s: omega = (right - left) / wheel_base = 0.6 / 0.065 rad/s, counter-
    clockwise, about the robot's centre."""
    env = pitch.make("BallFinding402", **WORLD)
    obs = drive(env, [-0.3 / V_MAX, 0.3 / V_MAX], 3)
    assert obs[OMEGA] == pytest.approx(0.6 / 0.065, rel=0.03)
    assert math.hypot(obs[X] + 1.0, obs[Y] + 0.5) < 0.005


def test_steps_per_action_and_discrete_rewards():
    env = pitch.make("BallFinding402", mode="continuous", steps_per_action=7,
                     experiment__max_decisions=3)
    env.reset()
    # A decision that stays 17 cells from the ball: step reward plus the shaping term
    # gamma Phi(s') - Phi(s) = progress * (17 - gamma * 17), as in the discrete mode.
    _, reward, *_ = env.step([0.0, 0.0])
    assert reward == pytest.approx(-1.0 + 17 * (1 - 0.99))
    env.step([0.0, 0.0])
    _, _, terminated, truncated, info = env.step([0.0, 0.0])
    assert truncated and not terminated
    assert info["episode_steps"] == 3 and info["metrics"]["physics_steps"] == 21
    # Chasing the ball ends terminated with the found reward (plus the last cell's shaping).
    trace, _ = episode(pitch.make("BallFinding402", **WORLD), 1, policy=chase())
    assert trace[-1][2] and not trace[-1][3] and trace[-1][1] >= 10.0
    assert len(trace) - 1 < 40  # about 2.2 m at up to 1 m/s, 0.1 s per decision


def test_same_seed_repeats_different_seed_differs(test_seed):
    env = pitch.make("ShootVsKeeper", mode="continuous")
    a, acts = episode(env, test_seed, action_seed=test_seed)
    b, _ = episode(env, test_seed, actions=acts)
    assert a == b
    starts = {key(env.reset(seed=test_seed + k)[0]) for k in range(6)}
    assert len(starts) == 6


def test_bad_arguments():
    with pytest.raises(ValueError, match="no continuous mode"):
        pitch.make("CliffWalking", mode="continuous")
    with pytest.raises(ValueError, match="expected 'discrete' or 'continuous'"):
        pitch.make("BallFinding402", mode="box")
    with pytest.raises(ValueError, match="steps_per_action must be at least 1"):
        pitch.make("BallFinding402", mode="continuous", steps_per_action=0)
    with pytest.raises(ValueError, match="mode='continuous' only"):
        pitch.make("BallFinding402", steps_per_action=4)
    env = pitch.make("BallFinding402", mode="continuous")
    env.reset()
    with pytest.raises(ValueError, match="outside Box"):
        env.step([1.01, 0.0])
    with pytest.raises(ValueError, match="'egocentric' or 'world'"):
        pitch.make("BallFinding402", mode="continuous", observation="index")
    with pytest.raises(ValueError, match="no state coordinates"):
        pitch.make("ShootVsKeeper", observation="coordinates")
    with pytest.raises(ValueError, match="shape \\(2,\\)"):
        env.step(1)
    with pytest.raises(TypeError):
        pitch.make("BallFinding402").step(np.zeros(2))


def replay_single(path, seed, actions, kw):
    """One continuous env seeded `seed` under `actions` with NEXT_STEP auto-reset."""
    env = pitch.make(path, seed=seed, mode="continuous", **kw)
    obs, _ = env.reset()
    out = [(key(obs), 0.0, False, False)]
    done = False
    for a in actions:
        if done:
            obs, _ = env.reset()
            out.append((key(obs), 0.0, False, False))
            done = False
            continue
        obs, r, term, trunc, _ = env.step(a)
        out.append((key(obs), r, term, trunc))
        done = term or trunc
    return out


@pytest.mark.parametrize("threads", [1, 2])
@pytest.mark.parametrize("rel,kw,steps", [
    ("shoot_vs_keeper.yaml", {"experiment__max_decisions": 6}, 20),
    ("ball_finding_402.yaml", {"experiment__max_decisions": 5,
                               "experiment__agent__start": "random"}, 16),
])
def test_vector_env_i_is_single_env_seeded_s_plus_i(rel, kw, steps, threads, test_seed):
    path, n = world(rel), 4
    venv = pitch.VectorEnv(path, num_envs=n, num_threads=threads, seed=test_seed,
                           mode="continuous", **kw)
    single = venv.single_observation_space
    assert venv.mode == "continuous" and isinstance(single, pitch.Box)
    assert venv.observation_space.shape == (n,) + single.shape
    assert venv.action_space.shape == (n, 2)
    venv.action_space.seed(test_seed)
    actions = [venv.action_space.sample() for _ in range(steps)]
    obs, _ = venv.reset()
    assert obs.dtype == np.float32 and obs.shape == (n,) + single.shape
    assert venv.observation_space.contains(obs)
    got = [[(key(obs[i].copy()), 0.0, False, False)] for i in range(n)]
    ends = 0
    for a in actions:
        o, r, term, trunc, info = venv.step(a)
        assert o.dtype == np.float32 and venv.observation_space.contains(o)
        ends += int(term.sum() + trunc.sum())
        for i in range(n):
            got[i].append((key(o[i].copy()), float(r[i]), bool(term[i]), bool(trunc[i])))
    assert ends > 0, "no episode ended: auto-reset untested"
    for i in range(n):
        assert got[i] == replay_single(path, test_seed + i, [a[i] for a in actions], kw), f"env {i}"


def test_vector_env_bad_actions():
    v = pitch.VectorEnv("BallFinding402", num_envs=3, mode="continuous")
    v.reset()
    with pytest.raises(ValueError, match="shape \\(3, 2\\)"):
        v.step(np.zeros(3))
    with pytest.raises(ValueError, match="outside Box"):
        v.step(np.array([[0, 0], [0, 2.0], [0, 0]]))
    with pytest.raises(ValueError, match="no continuous mode"):
        pitch.VectorEnv("CliffWalking", num_envs=2, mode="continuous")
