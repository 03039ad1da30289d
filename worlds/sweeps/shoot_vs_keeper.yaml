# Single-agent confrontation (the paper's section 4.2.1, tables 1 and 2): an attacker learns to
# beat a scripted goalkeeper; SARSA vs Q-learning, 10 seeds. Run by `pitch reproduce`.
name: shoot_vs_keeper
world: ../shoot_vs_keeper.yaml
vary:
  algo:
    key: learning.algo
    values: [sarsa, q-learning]
seeds: {first: 1, count: 10}
# SARSA against Q-learning on the greedy evaluation's goal rate.
questions:
  - {figure: goal_rate_greedy, factor: algo, axis: per-episode}
quick: {seeds: [1, 2], set: {training.episodes: 60, experiment.eval_episodes: 20}}
