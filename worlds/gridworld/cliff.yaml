# Cliff walking, Sutton & Barto example 6.6: 4 x 12, the cliff along the bottom row between
# start and goal. SARSA learns the safe path, Q-learning the optimal edge path (13 steps).
name: cliff
seed: 1
experiment:
  kind: gridworld
  rows: 4
  cols: 12
  start: [3, 0]
  goal: [3, 11]
  wind: []
  cliff: [{row: 3, cols: [1, 10]}]
  rewards: {step: -1.0, cliff: -100.0}
  cliff_returns_to_start: true
  max_steps: 100000
learning: {algo: sarsa, alpha: 0.5, gamma: 1.0, epsilon: 0.1}
training: {episodes: 500}
