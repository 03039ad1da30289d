# Team play, 2v2 against the scripted team (the paper's multi-agent comparison): SARSA vs
# optimized SARSA (teammates share experience triplets), 10 seeds. Run by `pitch reproduce`.
name: confrontation_2v2
world: ../confrontation_2v2.yaml
vary:
  algo:
    key: learning.algo
    values: [sarsa, optimized-sarsa]
seeds: {first: 1, count: 20}
quick: {seeds: [1, 2], set: {training.episodes: 30, experiment.eval_episodes: 4}}
