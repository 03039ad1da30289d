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
# The paper's team-play claim (section 4.3): sharing experience triplets raises the home team's
# possession and steal ratios, both from the same greedy evaluation episodes (summary.json).
# Each is one test (a family of one): paired by seed, Wilcoxon's signed-rank test.
questions:
  - figure: possession_ratio_home
    factor: algo
    axis: per-episode
    goal: higher home possession (greedy evaluation)
  - figure: steal_ratio_home
    factor: algo
    axis: per-episode
    goal: higher home steal ratio (greedy evaluation)
quick: {seeds: [1, 2], set: {training.episodes: 30, experiment.eval_episodes: 4}}
