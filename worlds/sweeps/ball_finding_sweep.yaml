# The small ball-finding sweep (docs/sweep_and_report.md): SARSA vs optimized SARSA on 402 and
# 1602 areas, 3 seeds, 60 episodes. Under a minute on 2 cores:
#   pitch sweep worlds/sweeps/ball_finding_sweep.yaml --out runs/bf-sweep
#   pitch report runs/bf-sweep --out runs/bf-report
name: ball_finding_sweep
world: ../ball_finding_402.yaml
set:
  training.episodes: 60
  learning.table: sparse      # only visited rows are stored: 1602 areas are 2.6M states
vary:
  algo:
    key: learning.algo
    values: [sarsa, optimized-sarsa]
  areas:
    values:
      "402": {name: ball_finding_402, experiment.grid.cols: 20, experiment.grid.rows: 20}
      "1602": {name: ball_finding_1602, experiment.grid.cols: 40, experiment.grid.rows: 40}
seeds: [1, 2, 3]
# The paper's question, asked once per axis (each question one Holm family: its comparisons
# at 402 and at 1602 areas). The report's bottom line answers exactly these.
questions:
  - {figure: converged_episode, factor: algo, axis: per-episode}
  - {figure: decisions_to_convergence, factor: algo, axis: per-environment-step}
quick: {seeds: [1, 2], set: {training.episodes: 30}}
