# The paper's claim (section 4.3: sharing experience between teammates raises the possession
# and steal ratios) asked again on the shipped team play of issue 24 (worlds/confrontation_2v2.yaml:
# dribblers, the contest rule, the guard action, linear SARSA over tile-coded team features):
# one learner per team (`shared`: every robot's decisions update the same weights, the linear
# form of optimized SARSA with beta = 1) against one learner per robot (`per-robot`: the
# independent learners of plain SARSA). Both configurations train on seeds 1..30 and meet the
# same evaluation kick-offs per seed (paired by seed); the figures are the greedy evaluation's
# (the last curve point), whose baselines (_random, _chase, _scripted) are on the same kick-offs.
# 30 seeds: the sd of the paired differences over 5 pairs (0.18 possession, 0.17 steals) would ask
# for about 100 seeds to detect 0.05 at 80% power; 30 (60 trainings of about 22.5 s of CPU) detect
# about 0.09. docs/confrontation.md has the measured answer and the power it has.
name: confrontation_2v2_sharing
world: ../confrontation_2v2.yaml
vary:
  learners:
    key: experiment.learners
    values: [per-robot, shared]
seeds: {first: 1, count: 30}
# The paper's claim, declared before the runs: sharing raises the home team's possession and
# steal ratios, both from the same greedy evaluation episodes (summary.json). Each is one test (a
# family of one): paired by seed, Wilcoxon's signed-rank test, power at alpha = 0.05.
questions:
  - figure: possession_ratio_home
    factor: learners
    axis: per-episode
    goal: higher home possession (greedy evaluation)
  - figure: steal_ratio_home
    factor: learners
    axis: per-episode
    goal: higher home steal ratio (greedy evaluation)
quick: {seeds: [1, 2], set: {training.episodes: 30, experiment.eval_episodes: 4}}
