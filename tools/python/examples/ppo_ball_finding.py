"""PPO (PyTorch, CPU) on continuous ball finding with random placements (docs/python.md).

    PYTHONPATH=build/release/tools/python /usr/bin/python3 tools/python/examples/ppo_ball_finding.py --minutes 5

Trains a Gaussian MLP policy on pitch.VectorEnv (egocentric observations in [-1, 1], the two
wheel speeds in [-1, 1]; the robot and the ball placed at random cell centres each episode) for
--minutes of wall time, then runs the greedy policy (the Gaussian's mean) on --eval-placements
held-out random placements (reset seeds no training environment uses) and prints
`success_rate: X` as its last line: the share of them in which the robot found the ball within
--max-decisions decisions. The network sees the observation plus the ball's bearing (features()).
Needs torch (Debian: python3-torch) and numpy; not gymnasium. The
learning rate falls linearly to 0 over the budget; with --updates the run repeats exactly for a
--seed, with the time budget alone the number of updates depends on the machine.

Auto-reset is Gymnasium's NEXT_STEP mode: the step after an episode ends only resets that
environment, so it is left out of the loss; the observation returned with a truncation is the
final one and is bootstrapped from, a termination (ball found) is not."""

import argparse
import sys
import time

import numpy as np
import torch
from torch import nn

import pitch


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--minutes", type=float, default=5.0, help="training wall time")
    p.add_argument("--updates", type=int, default=None, help="stop after this many updates")
    p.add_argument("--world", default="BallFinding402")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--num-envs", type=int, default=16)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--rollout", type=int, default=128, help="decisions per env per update")
    p.add_argument("--max-decisions", type=int, default=150, help="episode cut-off")
    p.add_argument("--eval-placements", type=int, default=20)
    p.add_argument("--lr", type=float, default=3e-4)
    args = p.parse_args(argv)
    if args.minutes <= 0 or args.num_envs < 1 or args.rollout < 1 or args.eval_placements < 1:
        p.error("--minutes, --num-envs, --rollout and --eval-placements must be positive")
    return args


def world_overrides(max_decisions):
    return {"experiment.agent.start": "random", "experiment.ball.position": "random",
            "experiment.max_decisions": max_decisions}


#: Where the egocentric observation holds the ball (tools/python/egocentric.h): ahead, left,
#: distance, each / the field's range.
BALL_AHEAD, BALL_LEFT, BALL_DISTANCE = 7, 8, 9


def features(obs):
    """The network's input: the egocentric observation plus the ball's bearing as a unit vector
    (ahead, left) / distance and the distance's square root. The observation scales positions by
    the whole field's range, so near the ball they are a few hundredths and the mean policy
    steers on tiny differences; the bearing is scale-free and the square root spreads the near
    distances. With the observation alone the greedy policy found the ball on 17 of 20 held-out
    placements after 5 minutes, with these 20 of 20 (docs/python.md)."""
    obs = torch.as_tensor(obs)
    ball = obs[..., BALL_AHEAD:BALL_LEFT + 1]
    dist = obs[..., BALL_DISTANCE:BALL_DISTANCE + 1]
    bearing = ball / ball.norm(dim=-1, keepdim=True).clamp_min(1e-6)
    return torch.cat([obs, bearing, dist.clamp_min(0).sqrt()], dim=-1)


class Agent(nn.Module):
    def __init__(self, obs_dim, act_dim=2, hidden=64):
        super().__init__()

        def mlp(out, scale):
            last = nn.Linear(hidden, out)
            nn.init.orthogonal_(last.weight, scale)
            nn.init.zeros_(last.bias)
            return nn.Sequential(nn.Linear(obs_dim, hidden), nn.Tanh(),
                                 nn.Linear(hidden, hidden), nn.Tanh(), last)

        self.actor, self.critic = mlp(act_dim, 0.01), mlp(1, 1.0)
        self.log_std = nn.Parameter(torch.full((act_dim,), -0.5))

    def value(self, obs):
        return self.critic(obs).squeeze(-1)

    def dist(self, obs):
        return torch.distributions.Normal(self.actor(obs), self.log_std.exp())


def evaluate(agent, args):
    """Greedy success share on held-out placements (reset seeds 10**6 + k)."""
    env = pitch.make(args.world, mode="continuous", overrides=world_overrides(args.max_decisions))
    found = 0
    for k in range(args.eval_placements):
        obs, _ = env.reset(seed=10**6 + k)
        while True:
            with torch.no_grad():
                action = agent.actor(features(obs)).clamp(-1, 1).numpy()
            obs, _, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                found += bool(info["success"])
                break
    return found / args.eval_placements


def train(args):
    torch.manual_seed(args.seed)
    torch.set_num_threads(1)
    n, T = args.num_envs, args.rollout
    venv = pitch.VectorEnv(args.world, num_envs=n, num_threads=args.threads, seed=args.seed,
                           mode="continuous", overrides=world_overrides(args.max_decisions))
    obs_dim = venv.single_observation_space.shape[0] + 3  # features()
    agent = Agent(obs_dim)
    opt = torch.optim.Adam(agent.parameters(), lr=args.lr, eps=1e-5)
    gamma, lam, clip, epochs, minibatches = 0.99, 0.95, 0.2, 10, 4

    obs_buf = torch.zeros(T, n, obs_dim)
    act_buf = torch.zeros(T, n, 2)
    logp_buf, rew_buf, val_buf = torch.zeros(T, n), torch.zeros(T, n), torch.zeros(T, n)
    term_buf, end_buf, valid_buf = torch.zeros(T, n), torch.zeros(T, n), torch.zeros(T, n)
    next_val_buf = torch.zeros(T, n)

    obs, _ = venv.reset(seed=args.seed)
    obs = features(obs)
    resetting = np.zeros(n, dtype=bool)  # this step only resets the env (NEXT_STEP)
    deadline = time.monotonic() + 60 * args.minutes
    update = episodes = successes = 0
    while time.monotonic() < deadline and (args.updates is None or update < args.updates):
        update += 1
        # The learning rate falls linearly to 0 over the budget (CleanRL's annealing): over
        # --updates when given (the run then repeats exactly for a seed), else over the minutes.
        if args.updates is not None:
            left = 1.0 - (update - 1) / args.updates
        else:
            left = max(0.0, (deadline - time.monotonic()) / (60 * args.minutes))
        for group in opt.param_groups:
            group["lr"] = args.lr * left
        for t in range(T):
            with torch.no_grad():
                d = agent.dist(obs)
                action = d.sample()
                logp = d.log_prob(action).sum(-1)
                val = agent.value(obs)
            nxt, reward, terminated, truncated, info = venv.step(action.clamp(-1, 1).numpy())
            nxt = features(nxt)
            ended = terminated | truncated
            obs_buf[t], act_buf[t], logp_buf[t], val_buf[t] = obs, action, logp, val
            rew_buf[t] = torch.as_tensor(reward, dtype=torch.float32)
            term_buf[t] = torch.as_tensor(terminated, dtype=torch.float32)
            end_buf[t] = torch.as_tensor(ended, dtype=torch.float32)
            valid_buf[t] = torch.as_tensor(~resetting, dtype=torch.float32)
            with torch.no_grad():
                next_val_buf[t] = agent.value(nxt)  # the final observation on an episode's end
            episodes += int(ended.sum())
            successes += int((info["success"] & ended).sum())
            resetting = ended
            obs = nxt

        adv = torch.zeros(T, n)
        last = torch.zeros(n)
        for t in reversed(range(T)):
            delta = rew_buf[t] + gamma * next_val_buf[t] * (1 - term_buf[t]) - val_buf[t]
            last = (delta + gamma * lam * (1 - end_buf[t]) * last) * valid_buf[t]
            adv[t] = last
        ret = adv + val_buf

        mask = valid_buf.reshape(-1).bool()
        b_obs, b_act = obs_buf.reshape(-1, obs_dim)[mask], act_buf.reshape(-1, 2)[mask]
        b_logp, b_adv, b_ret = logp_buf.reshape(-1)[mask], adv.reshape(-1)[mask], ret.reshape(-1)[mask]
        size = b_obs.shape[0]
        for _ in range(epochs):
            perm = torch.randperm(size)
            for idx in perm.chunk(minibatches):
                d = agent.dist(b_obs[idx])
                ratio = (d.log_prob(b_act[idx]).sum(-1) - b_logp[idx]).exp()
                a = b_adv[idx]
                a = (a - a.mean()) / (a.std() + 1e-8)
                pg = -torch.min(ratio * a, ratio.clamp(1 - clip, 1 + clip) * a).mean()
                v_loss = 0.5 * (agent.value(b_obs[idx]) - b_ret[idx]).pow(2).mean()
                loss = pg + 0.5 * v_loss
                opt.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(agent.parameters(), 0.5)
                opt.step()
        if update % 10 == 0:
            share = successes / episodes if episodes else 0.0
            print(f"update {update}: {update * T * n} decisions, {episodes} episodes, "
                  f"found {share:.2f}", file=sys.stderr, flush=True)
            episodes = successes = 0
    venv.close()
    return agent, update


def main(argv=None):
    args = parse_args(argv)
    start = time.monotonic()
    agent, updates = train(args)
    rate = evaluate(agent, args)
    print(f"{updates} updates, {updates * args.rollout * args.num_envs} decisions, "
          f"{time.monotonic() - start:.0f} s")
    print(f"success_rate: {rate:.2f}")


if __name__ == "__main__":
    main()
