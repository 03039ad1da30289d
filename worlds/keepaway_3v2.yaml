# Keepaway 3 v 2 (Stone, Sutton and Kuhlmann 2005, "Reinforcement Learning for RoboCup Soccer
# Keepaway"): three keepers (home robots) keep the ball from two takers (away robots) inside a
# 1.6 m square region at the centre of the MSRS field; the keeper with the ball learns, by
# SARSA(lambda) over tile coding, when to hold and to whom to pass. An episode ends when a taker
# touches the ball or the ball leaves the region; the return is its duration in seconds.
# The study's 20 m region and players are scaled to this platform's 7.5 cm robots and golf
# ball. Every key is documented in docs/keepaway.md and docs/world_format.md.
# The study's setting: identical keepers and takers (one speed cap), one learner per keeper,
# its LinearSarsaAgent (alpha 0.125 shared among the active tiles, lambda 0 with the traces of
# actions not chosen cleared, epsilon 0.01, weights from 0), random start placement, and
# actuator and kick noise drawn from a seeded stream per episode. The pass is the dribbler pass
# (the study's keepers kick at once): the keeper traps the ball on its dribbler, turns with it
# to face the teammate and kicks it to arrive at pass_arrival_speed (its default, 0.35 m/s;
# agents/with_ball.h). The walk-round pass (walk round the ball, strike it: 1.8-2.3 s a pass) is
# keepaway_3v2_walkround.yaml; the earlier setting (fast keepers, one shared learner, lambda 0.9)
# is keepaway_3v2_fast.yaml.
name: keepaway_3v2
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
  pass: dribbler              # trap, turn with the ball, kick (walk-round: keepaway_3v2_walkround)
  pass_speed: 1.2             # ball speed a pass's kick gives (the dribbler pass: at most), m/s
  strike_speed: 0.3           # robot speed while striking the pass, m/s
  hold_time: 0.1              # one HoldBall, s
  keeper_speed: 0.6           # keepers' speed cap, m/s (the study's players are identical)
  taker_speed: 0.6            # takers' speed cap, m/s
  control_gap: 0.03           # ball this close to a keeper (and slow): it decides, m
  control_speed: 0.3          # "slow", m/s
  taker_gap: 0.005            # a taker this close to the ball has it: the episode ends, m
  max_time: 60.0              # episodes are cut after this long, s
  hand_hold_distance: 0.8     # hand-coded policy: hold while no taker is this close, m
  start_jitter: 0.05          # takers' kick-off poses drawn +- this per axis, m
  start_placement: random     # keepers uniformly within region/4 of their kick-off points
  actuator_noise: 0.1         # every wheel command x (1 + U[-0.1, 0.1)) per tick
  kick_noise: 0.05            # a pass's direction turned by U[-0.05, 0.05) rad
  learners: per-keeper        # each keeper its own weights (the study's); or shared
  clear_unchosen_traces: true # the study's trace rule
  eval_episodes: 100          # kick-offs of the learned and benchmark evaluations
  tiles: {tilings: 32, distance: 0.24, angle_deg: 10, table_size: 32768}
learning:                     # the study's LinearSarsaAgent
  algo: sarsa-lambda
  alpha: 0.125                # shared among the 13 x 32 active tiles
  gamma: 1.0
  lambda: 0.0
  epsilon: 0.01
  initial_q: 0.0              # weights start at 0
training: {episodes: 48000}  # about 90 simulated hours: the study trains tens of hours (docs/keepaway.md)
