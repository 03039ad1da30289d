# Windy gridworld, Sutton & Barto example 6.5: 7 x 10, wind per column pushes toward row 0.
# The optimal path from start to goal takes 15 steps.
name: windy
seed: 1
experiment:
  kind: gridworld
  rows: 7
  cols: 10
  start: [3, 0]              # [row, col], row 0 at the top
  goal: [3, 7]
  wind: [0, 0, 0, 1, 1, 1, 2, 2, 1, 0]
  cliff: []
  rewards: {step: -1.0, cliff: -100.0}
  cliff_returns_to_start: true
  max_steps: 100000
learning: {algo: sarsa, alpha: 0.5, gamma: 1.0, epsilon: 0.1}
training: {episodes: 200}
