# Keepaway 3 v 2, the issue's done-when (issue 25): the shipped world (worlds/keepaway_3v2.yaml:
# the study's setting with the dribbler pass) trained to its plateau at the world's own budget
# (48000 episodes, about 90 simulated hours, about 100 s of CPU per run), 10 seeds. Every run
# evaluates the learned, random, always-hold and hand-coded keepers on its 100 evaluation
# kick-offs (summary.json's ratio_learned_<benchmark>); the report gives the ratios' IQM with
# bootstrap intervals over the seeds and the curve against simulated hours. Not part of
# `pitch reproduce` (about 17 min of CPU); its quick variant is seconds.
name: keepaway_3v2_plateau
world: ../keepaway_3v2.yaml
seeds: {first: 1, count: 10}
quick: {seeds: [1, 2], set: {training.episodes: 300, experiment.eval_episodes: 20}}
