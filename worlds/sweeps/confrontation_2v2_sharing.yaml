# The paper's claim (section 4.3: sharing experience between teammates raises the possession
# and steal ratios) asked again on the shipped team play of issue 24 (worlds/confrontation_2v2.yaml:
# dribblers, the contest rule, the guard action, linear SARSA over tile-coded team features):
# one learner per team (`shared`: every robot's decisions update the same weights, the linear
# form of optimized SARSA with beta = 1) against one learner per robot (`per-robot`: the
# independent learners of plain SARSA). Question: does sharing raise possession_ratio_home and
# steal_ratio_home (and goal_difference)? Both configurations train on seeds 1..10 and meet the
# same evaluation kick-offs per seed (paired by seed); the figures are the greedy evaluation's,
# whose baselines (_random, _chase, _scripted) are on the same kick-offs.
# docs/confrontation.md has the measured answer and the power it has.
name: confrontation_2v2_sharing
world: ../confrontation_2v2.yaml
vary:
  learners:
    key: experiment.learners
    values: [per-robot, shared]
seeds: {first: 1, count: 10}
quick: {seeds: [1, 2], set: {training.episodes: 30, experiment.eval_episodes: 4}}
