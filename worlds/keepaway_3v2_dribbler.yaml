# Keepaway 3 v 2 in the study's setting (keepaway_3v2.yaml) with the dribbler pass: the keeper
# traps the ball on its dribbler, turns with it to face the teammate and kicks it to arrive at
# 0.35 m/s; the receiver faces the ball and traps it (agents/with_ball.h). The walk-round pass of
# keepaway_3v2.yaml costs 1.8-2.3 s; this one about 1.4-1.9 s for the same passes, and none of
# it walking round the ball. Measured against the walk-round pass in docs/keepaway.md (sweep
# worlds/sweeps/keepaway_pass.yaml).
extends: keepaway_3v2.yaml
name: keepaway_3v2_dribbler
experiment:
  pass: dribbler
  pass_arrival_speed: 0.35    # the kick's power makes the ball reach the teammate this fast, m/s
