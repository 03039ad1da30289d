# Team play, 2v2 against the scripted team (the paper's multi-agent comparison): SARSA vs
# optimized SARSA (teammates share experience triplets), paired by seed (both algorithms train on
# seeds 1..N and meet the same evaluation kick-offs). 80 seeds: the spread of the paired
# differences over the first 20 seeds asked for about 72 seeds to detect 0.05 in the home
# possession ratio at 80% power (docs/confrontation.md; about 8 CPU-minutes per algorithm).
# Run by `pitch reproduce`.
name: confrontation_2v2
world: ../confrontation_2v2_tabular.yaml
vary:
  algo:
    key: learning.algo
    values: [sarsa, optimized-sarsa]
seeds: {first: 1, count: 80}
quick: {seeds: [1, 2], set: {training.episodes: 30, experiment.eval_episodes: 4}}
