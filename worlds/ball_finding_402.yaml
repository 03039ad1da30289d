# Ball finding on 402 areas (the paper's section 4.1): 20 x 20 cells of 20 x 14 cm plus the two
# goals. One robot learns to reach the ball's area; fixed start and ball about 2 m apart.
extends: msrs_field.yaml
name: ball_finding_402
experiment:
  kind: ball_finding
  grid: {cols: 20, rows: 20}
  agent: {start: [-1.0, -0.5, 0.0]}   # or: random (a random cell centre per episode)
  ball: {position: [1.0, 0.5]}       # or: random
  # step and found are the paper's; progress c is potential-based shaping, Phi(s) = -c x (cells
  # to the ball), F = gamma Phi(s') - Phi(s) with learning.gamma: the optimal policy is
  # unchanged. Set it to 0 (and initial_q to 0) for the paper's unshaped task
  # (worlds/sweeps/ball_finding_unshaped.yaml; docs/experiments.md).
  rewards: {step: -1.0, found: 10.0, progress: 1.0}
  max_decisions: 5000
  epoch: {tolerance: 0.3, timeout: 1.5, stay: 0.1}   # tolerance as a share of the cell size
learning:
  algo: sarsa
  alpha: {start: 0.5, end: 0.1, decay: linear, episodes: 50}
  gamma: 0.99
  epsilon: {start: 0.1, end: 0.01, decay: exponential, episodes: 50}
  # optimized-sarsa only (refused with sarsa): entities (default 4), beta (default 1.0)
  initial_q: -5.0    # pessimistic: a never-tried action does not look best to the greedy policy
training: {episodes: 100, checkpoint_every: 0}
