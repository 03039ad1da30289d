# Ball finding at full size (the paper's section 4.1 and fig. 7): SARSA vs optimized SARSA on
# 402 and 1602 areas, 10 seeds, 200 episodes each. Run by `pitch reproduce`.
name: ball_finding
world: ../ball_finding_402.yaml
set:
  training.episodes: 200
  learning.table: sparse
vary:
  algo:
    key: learning.algo
    values: [sarsa, optimized-sarsa]
  areas:
    values:
      "402": {name: ball_finding_402, experiment.grid.cols: 20, experiment.grid.rows: 20}
      "1602": {name: ball_finding_1602, experiment.grid.cols: 40, experiment.grid.rows: 40}
seeds: {first: 1, count: 10}
# The paper's question, asked once per axis (each question one Holm family: its comparisons
# at 402 and at 1602 areas). The report's bottom line answers exactly these.
questions:
  - {figure: converged_episode, factor: algo, axis: per-episode}
  - {figure: decisions_to_convergence, factor: algo, axis: per-environment-step}
quick: {seeds: [1, 2, 3], set: {training.episodes: 40}}
