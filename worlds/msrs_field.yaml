# The paper's MSRS platform: a 4.00 m x 2.80 m field (FIRA MiroSot large), two goals,
# a golf ball and one home robot. The default world; experiments extend it.
# Units SI: metres, seconds, kilograms, radians. Origin at the centre spot, x toward the
# away goal, y up. Every key is documented in docs/world_format.md.
name: msrs_field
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
  restitution: 0.5
  # position: [0.0, 0.0]   # kick-off spot; refused by the experiments, which place the ball
robot:
  size: 0.075
  mass: 0.5
  wheel_base: 0.065
  max_wheel_speed: 1.5
  max_wheel_accel: 6.0
  traction: 0.8
  kicker: {enabled: false, impulse: 0.05}
teams:
  home:
    robots:
      - start: [-1.0, 0.0, 0.0]
  away:
    robots: []
referee:
  possession_gap: 0.02
  possession_min_time: 0.1
  steal_max_free_time: 1.0
  # reset_on_goal: true    # refused by the experiments, which fix it
  max_speed: 20.0
