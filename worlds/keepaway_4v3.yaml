# Keepaway 4 v 3, the study's scaling (Stone, Sutton and Kuhlmann 2005, "Reinforcement
# Learning for RoboCup Soccer Keepaway": 3 v 2, 4 v 3 and 5 v 4 in 20, 25 and 30 m regions):
# 4 keepers (home robots) keep the ball from 3 takers (away robots) inside a 2.0 m square
# region (keepaway_3v2.yaml's 1.6 m x 1.25) at the centre of the MSRS field, in the study's
# setting of keepaway_3v2.yaml (equal speeds, one learner per keeper, lambda 0 with the study's
# trace rule, weights from 0, random placement, actuator and kick noise); the kick-off is
# agents::keepaway_kickoff's layout for 4 v 3. Keys: docs/keepaway.md, docs/world_format.md.
name: keepaway_4v3
seed: 1
physics: {dt: 0.0166667, velocity_iterations: 8, position_iterations: 3}
field:
  length: 4.00
  width: 2.80
  wall_restitution: 0.5
  wall_friction: 0.2
  goal: {width: 0.40, depth: 0.15}
ball:
  radius: 0.0213
  mass: 0.046
  rolling_deceleration: 0.3
  linear_damping: 0.05
  restitution: 0.1            # low ball-robot bounce: a receiver stops a pass
robot:                        # every keeper and taker (kickers: set by experiment.pass_speed)
  size: 0.075
  mass: 0.5
  wheel_base: 0.065
  max_wheel_speed: 1.5
  max_wheel_accel: 6.0
  traction: 0.8
teams:                        # kick-off poses (agents::keepaway_kickoff's layout)
  home:
    robots:
      - start: [-0.8, -0.8, 0.785398]
      - start: [0.48, -0.8, 2.111216]
      - start: [0.8, 0.16, -2.944197]
      - start: [0.16, 0.8, -1.768192]
  away:
    robots:
      - start: [-0.861739, 0.377101, -0.412498]
      - start: [-0.8, 0.48, -0.54042]
      - start: [-0.738261, 0.582899, -0.668341]
referee:
  possession_gap: 0.02
  possession_min_time: 0.1
  steal_max_free_time: 1.0
  max_speed: 20.0
experiment:
  kind: keepaway
  region: 2.0                 # side of the square, m
  centre: [0.0, 0.0]
  pass_speed: 1.2             # ball speed a pass's kick gives, m/s
  strike_speed: 0.3           # robot speed while striking the pass, m/s
  hold_time: 0.1              # one HoldBall, s
  keeper_speed: 0.6           # keepers' speed cap, m/s (the study's players are identical)
  taker_speed: 0.6            # takers' speed cap, m/s
  control_gap: 0.03           # ball this close to a keeper (and slow): it decides, m
  control_speed: 0.3          # "slow", m/s
  taker_gap: 0.005            # a taker this close to the ball has it: the episode ends, m
  max_time: 60.0              # episodes are cut after this long, s
  hand_hold_distance: 1.0     # hand-coded policy: hold while no taker is this close, m (0.8 x 1.25)
  start_jitter: 0.05          # takers' kick-off poses drawn +- this per axis, m
  start_placement: random     # keepers uniformly within region/4 of their kick-off points
  actuator_noise: 0.1         # every wheel command x (1 + U[-0.1, 0.1)) per tick
  kick_noise: 0.05            # a pass's direction turned by U[-0.05, 0.05) rad
  learners: per-keeper        # each keeper its own weights (the study's); or shared
  clear_unchosen_traces: true # the study's trace rule
  eval_episodes: 100          # kick-offs of the learned and benchmark evaluations
  tiles: {tilings: 32, distance: 0.24, angle_deg: 10, table_size: 65536}
learning:                     # the study's LinearSarsaAgent
  algo: sarsa-lambda
  alpha: 0.125                # shared among the 19 x 32 active tiles
  gamma: 1.0
  lambda: 0.0
  epsilon: 0.01
  initial_q: 0.0              # weights start at 0
training: {episodes: 6000}
