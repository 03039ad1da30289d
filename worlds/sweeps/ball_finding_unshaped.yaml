# Ball finding with the paper's rewards alone (step -1, found +10; no progress shaping, Q
# starting at 0): SARSA vs optimized SARSA on 402 and 1602 areas, 10 seeds. The shipped worlds
# shape with the distance to the ball and start pessimistic (ball_finding.yaml), which makes the
# task nearly one step deep; this sweep is the unshaped task the paper's figures 4-6 draw, and
# asks the paper's question on it, per episode (converged_episode) and per environment step
# (decisions_to_convergence). Run by `pitch reproduce`.
name: ball_finding_unshaped
world: ../ball_finding_402.yaml
set:
  experiment.rewards.progress: 0
  learning.initial_q: 0
  learning.alpha: 0.5
  learning.table: sparse
vary:
  algo:
    key: learning.algo
    values: [sarsa, optimized-sarsa]
  areas:
    values:
      "402": {name: ball_finding_402_unshaped, experiment.grid.cols: 20, experiment.grid.rows: 20, training.episodes: 300}
      "1602": {name: ball_finding_1602_unshaped, experiment.grid.cols: 40, experiment.grid.rows: 40, training.episodes: 1000}
seeds: {first: 1, count: 10}
# The paper's question, asked once per axis (each question one Holm family: its comparisons
# at 402 and at 1602 areas). The report's bottom line answers exactly these.
questions:
  - {figure: converged_episode, factor: algo, axis: per-episode}
  - {figure: decisions_to_convergence, factor: algo, axis: per-environment-step}
quick: {seeds: [1, 2], set: {training.episodes: 30}}
