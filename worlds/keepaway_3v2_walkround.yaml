# Keepaway 3 v 2 in the study's setting (keepaway_3v2.yaml) with the walk-round pass: the
# keeper walks round the ball to stand behind it on the line to the teammate and strikes it
# (agents/shoot_actions.h BallAction), 1.8-2.3 s a pass, against 1.4-1.9 s for the dribbler pass
# of keepaway_3v2.yaml. Measured against the dribbler pass in docs/keepaway.md (sweep
# worlds/sweeps/keepaway_pass.yaml); its curve is flat from about 18 simulated hours.
extends: keepaway_3v2.yaml
name: keepaway_3v2_walkround
experiment:
  pass: walk-round
training: {episodes: 24000}  # 24 simulated hours (30 s of CPU)
