# Keepaway 3 v 2 (Stone, Sutton and Kuhlmann 2005): SARSA(lambda) keepers over tile coding,
# lambda 0 (the study's) against 0.9, 10 seeds of 6000 episodes (about 8 simulated hours each);
# every run also evaluates the random, always-hold and hand-coded keepers on its kick-offs.
# The last sweep of `pitch reproduce` (minutes; its quick variant, seconds).
name: keepaway_3v2
world: ../keepaway_3v2.yaml
vary:
  lambda:
    key: learning.lambda
    values: [0.0, 0.9]
seeds: {first: 1, count: 10}
quick: {seeds: [1, 2], set: {training.episodes: 300, experiment.eval_episodes: 20}}
