# The pass hypothesis of keepaway 3 v 2 (issue 25): the study's setting
# (worlds/keepaway_3v2.yaml) with the walk-round pass (the keeper walks round the ball and
# strikes it, about 1.7 s; worlds/keepaway_3v2_walkround.yaml) against its dribbler pass (trap,
# turn with the ball, kick: the receive-turn-pass cycle of docs/confrontation.md), the same
# learner, benchmarks and kick-offs,
# 10 seeds of 6000 episodes each. Every run evaluates the random, always-hold and hand-coded
# keepers with its own pass (summary.json's ratio_learned_<benchmark>).
name: keepaway_pass
world: ../keepaway_3v2.yaml
vary:
  pass:
    key: experiment.pass
    values: [walk-round, dribbler]
set: {training.episodes: 6000}
seeds: {first: 1, count: 10}
quick: {seeds: [1, 2], set: {training.episodes: 300, experiment.eval_episodes: 20}}
