# The paper's team-play setting as shipped before issue 24 (no dribbler, no guard action, the
# tabular learners on the 6 x 4 grid): the world of worlds/sweeps/confrontation_2v2.yaml, the
# paper's SARSA vs optimized SARSA comparison (80 seeds, docs/confrontation.md), whose figures it
# reproduces bit for bit (its name is kept so that its runs are named as before).
# Two against two (DESIGN.md sections 3 and 5): the home team learns (learning.algo: sarsa or
# optimized-sarsa, teammates sharing experience with weight beta); the away team is scripted
# (chasers pushing the ball toward the home goal, the last robot a keeper) or learns too
# (opponent.kind: learning). Roles by team size: 2v2 has attacker and defender only (26^2 x 4 x 2
# = 5,408 states). summary.json holds the greedy team's figures and, on the same kick-offs, a
# random-action team's (_random) and the scripted team's on the home side (_scripted).
# Every key is documented in docs/confrontation.md.
extends: msrs_field.yaml
name: confrontation_2v2
ball: {restitution: 0.1}
robot: {kicker: {enabled: true, impulse: 0.05}}
teams:
  home: {robots: [{start: [-0.4, 0.0, 0.0]}]}
  away: {robots: [{start: [0.4, 0.0, 3.14159]}]}
referee: {possession_gap: 0.03}
experiment:
  kind: confrontation
  team_size: 2
  grid: {cols: 6, rows: 4}          # learners' coarse grid: 26 areas
  epoch: {tolerance: 0.3, timeout: 1.0, stay: 0.1}
  epoch_time: 0.4                   # every decision epoch, all robots at once
  role_hysteresis: 0.1
  chase: collect                    # action 0 goes for the ball and stops touching it (the referee
                                    # then gives control: with-ball actions); push: the old chase
  max_decisions: 150                # 60 s of play per episode
  opponent:
    kind: scripted                  # or learning (head to head)
    # algo: sarsa                   # a learning opponent's algorithm (kind: learning only)
    # skill: 0.5                    # scripted opponents' wheel-speed scale (the default)
    # keeper: {speed: 0.4, reaction_delay: 0.3, line_offset: 0.05, gain: 8.0}   # the default
    # (the scripted-opponent keys are refused with kind: learning, so the defaults stay unset)
  actions: {approach_speed: 0.8, shot_speed: 1.2, dribble_speed: 0.35, dribble_distance: 0.25, timeout: 3.0}
  rewards: {goal: 10.0, conceded: -10.0, steal: 2.0, lost: -2.0, attacker_progress: 1.0,
            defender_goal_side: 0.05, step: -0.01, possession: 0.0}
  eval_episodes: 10
  checkpoints: 6
learning:
  algo: sarsa
  alpha: 0.2
  gamma: 0.95
  epsilon: {start: 0.2, end: 0.05, decay: linear, episodes: 300}
  # beta: 1.0                     # optimized-sarsa only: weight of a teammate's experience
  initial_q: 0.0
training: {episodes: 300}
