# Ball finding on 402 areas: tabular SARSA against SARSA(lambda) with lambda 0.5 and 0.9 (the linear
# learner over unit tiles: one weight per (state, action), replacing traces), 10 seeds, on the
# shipped shaped task and on the paper's unshaped one (no progress shaping, Q from 0, alpha
# 0.5). Figures in README (converged_episode and decisions to convergence).
name: ball_finding_sarsa_lambda
world: ../ball_finding_402.yaml
set:
  training.episodes: 200
vary:
  algo:
    values:
      sarsa: {learning.algo: sarsa}
      sarsa-lambda-0.5: {learning.algo: sarsa-lambda, learning.lambda: 0.5}
      sarsa-lambda-0.9: {learning.algo: sarsa-lambda, learning.lambda: 0.9}
  task:
    values:
      shaped: {}
      unshaped: {experiment.rewards.progress: 0, learning.initial_q: 0, learning.alpha: 0.5}
seeds: {first: 1, count: 10}
# Each SARSA(lambda) against tabular SARSA, per episode and per environment step (each question
# one Holm family: lambda 0.5 and 0.9 on both tasks, 4 comparisons).
questions:
  - {figure: converged_episode, factor: algo, against: sarsa, axis: per-episode}
  - {figure: decisions_to_convergence, factor: algo, against: sarsa, axis: per-environment-step}
quick: {seeds: [1, 2], set: {training.episodes: 30}}
