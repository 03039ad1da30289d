# Optimized SARSA's sharing weight (the paper's beta) on 402 areas: beta 0 (K = 4 independent
# SARSA learners, each on its own copy), 0.25, 0.5 and 1 (one shared table: the K tables would
# stay identical), 10 seeds, 200 episodes, beside the budget-matched baseline: one SARSA learner
# on one copy. The greedy evaluation reads actor 0's table; at beta 0 actor 0 is SARSA bit for
# bit on its own copy while the run is charged all four copies' environment steps, so "beta 0
# per environment step" measures the 4x charge: compare per environment step against sarsa
# (decisions_to_convergence), not against beta 0.
#   pitch sweep worlds/sweeps/optimized_sarsa_beta.yaml --out runs/beta
#   pitch report runs/beta --out runs/beta-report
name: optimized_sarsa_beta
world: ../ball_finding_402.yaml
set:
  training.episodes: 200
  learning.table: sparse
vary:
  learner:
    values:
      "sarsa": {learning.algo: sarsa}
      "beta0": {learning.algo: optimized-sarsa, learning.beta: 0}
      "beta0.25": {learning.algo: optimized-sarsa, learning.beta: 0.25}
      "beta0.5": {learning.algo: optimized-sarsa, learning.beta: 0.5}
      "beta1": {learning.algo: optimized-sarsa, learning.beta: 1}
seeds: {first: 1, count: 10}
# Every beta against the budget-matched baseline, one SARSA learner on one copy: per environment
# step (the data actor 0's table learned from) and per episode. Each question one Holm family of
# 4 comparisons; beta vs beta is exploratory.
questions:
  - {figure: decisions_to_convergence, factor: learner, against: sarsa, axis: per-environment-step}
  - {figure: converged_episode, factor: learner, against: sarsa, axis: per-episode}
quick: {seeds: [1, 2, 3], set: {training.episodes: 40}}
