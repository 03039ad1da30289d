# Three against three (DESIGN.md sections 3 and 5, issue 24): the home team learns against the
# scripted away team (chasers pushing the ball toward the home goal, the last robot a keeper),
# set up as worlds/confrontation_2v2.yaml: dribblers, the contest rule, the guard action and
# linear SARSA over the tile-coded team features (agents/team_features.h; 22 state variables
# with two teammates and three opponents). 3v3 has all three roles (attacker, supporter,
# defender). For the paper's tabular learners (26^2 x 4 x 3 = 8,112 states) set
# learning.algo to sarsa / optimized-sarsa and drop learning.lambda. Every key is documented
# in docs/confrontation.md.
extends: msrs_field.yaml
name: confrontation_3v3
ball: {restitution: 0.1}
robot: {kicker: {enabled: true, impulse: 0.05}, dribbler: {enabled: true}}
teams:
  home: {robots: [{start: [-0.4, 0.0, 0.0]}]}
  away: {robots: [{start: [0.4, 0.0, 3.14159]}]}
referee: {possession_gap: 0.03, contest_by_dribbler: true}
experiment:
  kind: confrontation
  team_size: 3
  grid: {cols: 6, rows: 4}          # learners' coarse grid: 26 areas
  epoch: {tolerance: 0.3, timeout: 1.0, stay: 0.1}
  epoch_time: 0.4                   # every decision epoch, all robots at once
  role_hysteresis: 0.1
  chase: collect                    # action 0 goes for the ball and stops touching it
  guard: true                       # without the ball, action 3 guards the own goal line
  max_decisions: 150                # 60 s of play per episode
  opponent:
    kind: scripted                  # or learning (head to head)
    # algo: sarsa                   # a learning opponent's algorithm (kind: learning only)
    # skill: 0.5                    # scripted opponents' wheel-speed scale (the default)
    # keeper: {speed: 0.4, reaction_delay: 0.3, line_offset: 0.05, gain: 8.0}   # the default
    # (the scripted-opponent keys are refused with kind: learning, so the defaults stay unset)
  actions: {approach_speed: 0.8, shot_speed: 1.2, dribble_speed: 0.35, dribble_distance: 0.25, timeout: 3.0}
  # As the 2v2 world (issue 24), a steal pays nothing extra, but holding the ball pays 0.4 per
  # epoch (0.3 in 2v2; in 3v3, 0.3 left 9.5% of decisions with the ball and 0.6 taught the team
  # to hold the ball instead of scoring: docs/confrontation.md, fourth session).
  rewards: {goal: 10.0, conceded: -10.0, steal: 0.0, lost: 0.0, attacker_progress: 1.0,
            defender_goal_side: 0.05, step: -0.01, possession: 0.4}
  # learners: shared                # sarsa-lambda: one learner per team (the default), or per-robot
  # tiles: {tilings: 8, distance: 0.4, angle_deg: 30, table_size: 131072}   # the default
  eval_episodes: 10
  checkpoints: 6
learning:
  algo: sarsa-lambda                # linear SARSA over the team features, as the 2v2 world
  alpha: 0.2                        # shared among the 20 x 8 active tiles
  gamma: 0.95
  lambda: 0.7
  epsilon: {start: 0.2, end: 0.05, decay: linear, episodes: 1200}
  initial_q: 0.0
training: {episodes: 1200}          # 800 in 2v2; 3v3 needs 1200 (45 s of CPU)
