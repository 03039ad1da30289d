# Shooting against a scripted goalkeeper (the paper's section 4.2.1, tables 1 and 2). One home
# attacker learns; one away keeper stays on its line and follows the ball's y (late and at a
# limited speed). Episodes start with the attacker touching the ball behind it. Every key is
# documented in docs/world_format.md and docs/confrontation.md.
extends: msrs_field.yaml
name: shoot_vs_keeper
ball: {restitution: 0.1}            # low ball-robot bounce: a push does not knock the ball away
robot: {kicker: {enabled: true, impulse: 0.05}}
teams:
  home: {robots: [{start: [0.5, 0.0, 0.0]}]}
  away: {robots: [{start: [1.95, 0.0, 1.5708]}]}
referee: {possession_gap: 0.03}     # see sim/README.md: possession flickers at the 2 cm default
experiment:
  kind: shoot
  grid: {cols: 10, rows: 10}        # ball finding while the attacker has no ball
  epoch: {tolerance: 0.3, timeout: 1.5, stay: 0.1}
  buckets:                          # the paper's tables 1 and 2
    angle_deg: [15, 30, 45, 60, 75]
    distance_cm: [40, 80, 120, 160, 200, 240, 300, 400]
  keeper: {speed: 0.5, reaction_delay: 0.2, line_offset: 0.05, gain: 8.0}
  actions: {approach_speed: 0.8, shot_speed: 1.2, dribble_speed: 0.35, dribble_distance: 0.25, timeout: 3.0}
  rewards: {goal: 10.0, save: -5.0, lost: -1.0, timeout: -2.0, step: -0.1}
  placement: {x: [0.3, 1.5], y: [-0.9, 0.9]}
  max_decisions: 30
  shot_aim: 0.06
  eval_episodes: 100
learning:
  algo: sarsa
  alpha: {start: 0.3, end: 0.1, decay: linear, episodes: 500}
  gamma: 0.95
  epsilon: {start: 0.3, end: 0.02, decay: exponential, episodes: 500}
  # optimized-sarsa only (refused with sarsa): entities (default 4), beta (default 1.0)
  initial_q: 0.0
training: {episodes: 600, checkpoint_every: 0}
