# Keepaway 3 v 2 (Stone, Sutton and Kuhlmann 2005) in the study's setting
# (worlds/keepaway_3v2.yaml: equal speeds, lambda 0 with the study's trace rule, weights from 0,
# random placement, actuator and kick noise, the dribbler pass): one learner per keeper (the
# study's) against one shared by the keepers, 10 seeds of 3500 episodes (about 5 simulated
# hours each, far short of the world's 48000: the budget of `pitch reproduce`; the curve still
# rises there, the plateau is worlds/sweeps/keepaway_3v2_plateau.yaml); every run also
# evaluates the random, always-hold and hand-coded keepers on its kick-offs (summary.json's
# ratio_learned_<benchmark>).
# The last sweep of `pitch reproduce` (minutes; its quick variant, seconds).
name: keepaway_3v2
world: ../keepaway_3v2.yaml
vary:
  learners:
    key: experiment.learners
    values: [per-keeper, shared]
set: {training.episodes: 3500}
seeds: {first: 1, count: 10}
# One learner per keeper against one shared learner, on the greedy evaluation's episode
# duration. (Learned against the benchmark keepers is a ratio inside every run,
# ratio_learned_<benchmark>: shown in the tables, not a factor to compare.)
questions:
  - {figure: episode_duration_learned, factor: learners, axis: per-episode}
quick: {seeds: [1, 2], set: {training.episodes: 300, experiment.eval_episodes: 20}}
