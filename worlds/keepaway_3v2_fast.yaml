# Keepaway 3 v 2 (Stone, Sutton and Kuhlmann 2005, "Reinforcement Learning for RoboCup Soccer
# Keepaway"): three keepers (home robots) keep the ball from two takers (away robots) inside a
# 1.6 m square region at the centre of the MSRS field; the keeper with the ball learns, by
# SARSA(lambda) over tile coding, when to hold and to whom to pass. An episode ends when a taker
# touches the ball or the ball leaves the region; the return is its duration in seconds.
# The study's 20 m region and players are scaled to this platform's 7.5 cm robots and golf
# ball. Every key is documented in docs/keepaway.md and docs/world_format.md.
# This is the earlier shipped setting, kept as a named variant: keepers twice as fast as the
# takers, one learner shared by the keepers, lambda 0.9 and optimistic initial values, the
# corner kick-off with +-5 cm jitter and no noise. The study's setting is keepaway_3v2.yaml.
name: keepaway_3v2_fast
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
  home:                       # keepers: three corners, 0.2 m inside the region, facing the centre
    robots:
      - start: [-0.6, -0.6, 0.785398]
      - start: [0.6, -0.6, 2.356194]
      - start: [0.6, 0.6, -2.356194]
  away:                       # takers: together in the fourth corner
    robots:
      - start: [-0.642426, 0.557574, -0.714805]
      - start: [-0.557574, 0.642426, -0.855991]
referee:
  possession_gap: 0.02
  possession_min_time: 0.1
  steal_max_free_time: 1.0
  max_speed: 20.0
experiment:
  kind: keepaway
  region: 1.6                 # side of the square, m
  centre: [0.0, 0.0]
  pass_speed: 1.2             # ball speed a pass's kick gives, m/s
  strike_speed: 0.3           # robot speed while striking the pass, m/s
  hold_time: 0.1              # one HoldBall, s
  keeper_speed: 0.9           # keepers' speed cap, m/s
  taker_speed: 0.45           # takers' speed cap, m/s
  control_gap: 0.03           # ball this close to a keeper (and slow): it decides, m
  control_speed: 0.3          # "slow", m/s
  taker_gap: 0.005            # a taker this close to the ball has it: the episode ends, m
  max_time: 60.0              # episodes are cut after this long, s
  hand_hold_distance: 0.8     # hand-coded policy: hold while no taker is this close, m
  start_jitter: 0.05          # kick-off poses drawn +- this per axis, m
  eval_episodes: 100          # kick-offs of the learned and benchmark evaluations
  tiles: {tilings: 32, distance: 0.24, angle_deg: 10, table_size: 32768}
learning:
  algo: sarsa-lambda
  alpha: 0.125                # shared among the 13 x 32 active tiles
  gamma: 1.0
  lambda: 0.9                 # trace decay (replacing traces)
  epsilon: 0.01
  initial_q: 10.0             # optimistic (s): every action is tried before it is judged
training: {episodes: 6000}   # about 8 simulated hours of play
