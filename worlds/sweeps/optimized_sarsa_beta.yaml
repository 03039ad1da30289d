# Optimized SARSA's sharing weight (the paper's beta) on 402 areas: beta 0 (K = 4 independent
# SARSA learners, each on its own copy), 0.25, 0.5 and 1 (one shared table: the K tables would
# stay identical), 10 seeds, 200 episodes. Compare per episode and per environment step:
#   pitch sweep worlds/sweeps/optimized_sarsa_beta.yaml --out runs/beta
#   pitch report runs/beta --out runs/beta-report
name: optimized_sarsa_beta
world: ../ball_finding_402.yaml
set:
  training.episodes: 200
  learning.algo: optimized-sarsa
  learning.table: sparse
vary:
  beta:
    key: learning.beta
    values: [0, 0.25, 0.5, 1]
seeds: {first: 1, count: 10}
quick: {seeds: [1, 2, 3], set: {training.episodes: 40}}
