"""An environment checker written from Gymnasium's documented Env rules (gymnasium.Env,
"Handling time limits", the seeding section of reset()):

- observation_space / action_space are spaces; reset(*, seed=None, options=None) returns
  (obs, info) with obs in observation_space and info a dict; reset is keyword-only;
- step(action) returns (obs, reward, terminated, truncated, info): obs in the space, reward a
  float (SupportsFloat), terminated and truncated bools, info a dict;
- terminated and truncated are not both true; after either the episode is over (pitch refuses
  another step until reset); a time-limit cut is truncated, not terminated;
- reset(seed=s) makes the episode repeat exactly under the same actions; the action space's
  sample() repeats after seed(); a different seed gives a different episode when the env is
  random (`random` says so);
- render() returns an (H, W, 3) uint8 array; close() may be called twice.

Both observation/action modes: Discrete observations and actions (ints), and the continuous
mode's Box observations (float32 arrays of the space's shape and dtype, a fresh array every
call) and Box actions (an action outside the box, not finite or of another shape is refused).
Observations are compared bit for bit (an array by its dtype, shape and bytes).
"""

import numpy as np

import pitch


def key(obs):
    """A hashable form of an observation that compares bit for bit."""
    if isinstance(obs, np.ndarray):
        return (obs.dtype.str, obs.shape, obs.tobytes())
    return obs


def _check_obs(env, obs):
    assert env.observation_space.contains(obs), f"observation {obs!r} outside {env.observation_space}"
    if isinstance(env.observation_space, pitch.spaces.Box):
        assert isinstance(obs, np.ndarray) and obs.dtype == env.observation_space.dtype
        assert obs.shape == env.observation_space.shape


def bad_actions(space):
    """Actions outside `space` that a step must refuse."""
    if isinstance(space, pitch.spaces.Discrete):
        return [-1, int(space.n)]
    high = space.high.astype(np.float64)
    over = high.copy()
    over[0] = high[0] * 1.5 + 1.0
    nan = high.copy()
    nan[-1] = np.nan
    return [over, -over, nan, np.zeros(space.shape[0] + 1, dtype=space.dtype)]


def check_reset(env, seed):
    out = env.reset(seed=seed)
    assert isinstance(out, tuple) and len(out) == 2, f"reset() returned {out!r}, not (obs, info)"
    obs, info = out
    _check_obs(env, obs)
    assert isinstance(info, dict)
    try:
        env.reset(seed)  # positional seed: Gymnasium's reset is keyword-only
    except TypeError:
        pass
    else:
        raise AssertionError("reset(seed) accepted a positional argument")
    obs2, _ = env.reset(seed=seed, options=None)
    assert key(obs2) == key(obs)
    if isinstance(obs, np.ndarray):
        assert obs is not obs2 and not np.shares_memory(obs, obs2), "reset() reused its array"
    return obs


def check_step(env, action):
    out = env.step(action)
    assert isinstance(out, tuple) and len(out) == 5, "step() must return a 5-tuple"
    obs, reward, terminated, truncated, info = out
    _check_obs(env, obs)
    assert isinstance(reward, (float, np.floating)), f"reward {reward!r} is not a float"
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert isinstance(info, dict)
    assert not (terminated and truncated), "terminated and truncated at once"
    return obs, float(reward), terminated, truncated, info


def episode(env, seed, actions=None, policy=None, action_seed=0, limit=100000):
    """One episode: actions from `policy(obs)`, else from the seeded action space; returns the
    list of (key(obs), reward, terminated, truncated) and the actions taken."""
    obs = check_reset(env, seed)
    env.action_space.seed(action_seed)
    trace, taken = [(key(obs), 0.0, False, False)], []
    for t in range(limit):
        if actions is not None:
            if t >= len(actions):
                break
            a = actions[t]
        elif policy is not None:
            a = policy(obs)
        else:
            a = env.action_space.sample()
        obs, r, term, trunc, _ = check_step(env, a)
        trace.append((key(obs), r, term, trunc))
        taken.append(a)
        if term or trunc:
            break
    return trace, taken


def check_time_limit(env, max_steps, seed=7, action=None):
    """`action` (default 0, or zero wheel speeds) repeated, never reaching the goal, is cut after
    max_steps decisions: the last step is truncated, not terminated, and no step before it ends
    the episode."""
    if action is None:
        space = env.action_space
        action = np.zeros(space.shape, space.dtype) if isinstance(space, pitch.spaces.Box) else 0
    trace, _ = episode(env, seed, actions=[action] * (max_steps + 1))
    assert len(trace) == max_steps + 1
    assert trace[-1][3] and not trace[-1][2]
    assert not any(t[2] or t[3] for t in trace[:-1])


def check_env(env, random, policy=None, max_steps=None, seed=7):
    """Applies every rule above to `env`. `random`: the env draws its start from the seed.
    `policy`: a policy that terminates an episode (default: the seeded random actions);
    `max_steps`: the env's time limit, to check that a cut is `truncated`."""
    assert isinstance(env.observation_space, pitch.spaces.Space)
    assert isinstance(env.action_space, pitch.spaces.Space)

    # Action sampling is seeded.
    env.action_space.seed(3)
    a = [env.action_space.sample() for _ in range(20)]
    env.action_space.seed(3)
    assert [key(x) for x in a] == [key(env.action_space.sample()) for _ in range(20)]
    assert all(env.action_space.contains(x) for x in a)

    # An episode that ends by termination (the first of 20 seeds whose episode does); it
    # repeats exactly under the same seed and actions.
    for seed in range(seed, seed + 20):
        trace, taken = episode(env, seed, policy=policy, action_seed=seed)
        if trace[-1][2]:
            break
    assert trace[-1][2], "no episode of 20 seeds terminated"
    again, _ = episode(env, seed, actions=taken, action_seed=seed)
    assert again == trace, "reset(seed=...) did not repeat the episode"
    # Over: no further step until reset.
    try:
        env.step(taken[0])
    except RuntimeError:
        pass
    else:
        raise AssertionError("step() after the episode ended was accepted")

    # Out-of-space actions are refused.
    for bad in bad_actions(env.action_space):
        env.reset(seed=seed)
        try:
            env.step(bad)
        except (ValueError, IndexError):
            pass
        else:
            raise AssertionError(f"action {bad} outside {env.action_space} accepted")

    # A different seed: a different start when the env is random, the same when it is not.
    starts = {key(env.reset(seed=s)[0]) for s in range(seed, seed + 8)}
    if random:
        assert len(starts) > 1, "eight seeds gave the same start"
    else:
        assert len(starts) == 1

    if max_steps is not None:
        check_time_limit(env, max_steps, seed)

    frame = env.render()
    assert isinstance(frame, np.ndarray) and frame.dtype == np.uint8
    assert frame.ndim == 3 and frame.shape[2] == 3
    assert frame.std() > 0, "render() drew a blank frame"
    env.close()
    env.close()
