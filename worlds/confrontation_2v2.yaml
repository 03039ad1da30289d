# Two against two (DESIGN.md sections 3 and 5, issue 24): the home team learns against the
# scripted away team (chasers pushing the ball toward the home goal, the last robot a keeper).
# Every robot has a dribbler (robot.dribbler) and the contest rule decides a ball both teams
# touch (referee.contest_by_dribbler). The shipped learner is linear SARSA over tile-coded
# continuous features (learning.algo: sarsa-lambda; distances and angles to ball, goals,
# teammate and opponents in each robot's frame, possession flag and role: agents/team_features.h),
# with experiment.tiles and experiment.learners at their defaults (shown as comments). The
# paper's tabular learners (own area x ball area x possession flag x role on the 6 x 4 grid) and
# the paper's setting without the dribbler: worlds/confrontation_2v2_tabular.yaml. Without the ball,
# action 3 guards the own goal (experiment.guard). summary.json holds the greedy team's figures
# and, on the same kick-offs, a random-action team's (_random), the always-go-for-the-ball
# team's (_chase) and the scripted team's on the home side (_scripted).
# Every key is documented in docs/confrontation.md.
extends: msrs_field.yaml
name: confrontation_2v2
ball: {restitution: 0.1}
robot: {kicker: {enabled: true, impulse: 0.05}, dribbler: {enabled: true}}
teams:
  home: {robots: [{start: [-0.4, 0.0, 0.0]}]}
  away: {robots: [{start: [0.4, 0.0, 3.14159]}]}
referee: {possession_gap: 0.03, contest_by_dribbler: true}
experiment:
  kind: confrontation
  team_size: 2
  grid: {cols: 6, rows: 4}          # learners' coarse grid: 26 areas
  epoch: {tolerance: 0.3, timeout: 1.0, stay: 0.1}
  epoch_time: 0.4                   # every decision epoch, all robots at once
  role_hysteresis: 0.1
  chase: collect                    # action 0 goes for the ball and stops touching it (the referee
                                    # then gives control: with-ball actions); push: the old chase
  guard: true                       # without the ball, action 3 guards the own goal line
  max_decisions: 150                # 60 s of play per episode
  opponent:
    kind: scripted                  # or learning (head to head)
    # algo: sarsa                   # a learning opponent's algorithm (kind: learning only)
    # skill: 0.5                    # scripted opponents' wheel-speed scale (the default)
    # keeper: {speed: 0.4, reaction_delay: 0.3, line_offset: 0.05, gain: 8.0}   # the default
    # (the scripted-opponent keys are refused with kind: learning, so the defaults stay unset)
  actions: {approach_speed: 0.8, shot_speed: 1.2, dribble_speed: 0.35, dribble_distance: 0.25, timeout: 3.0}
  # Holding the ball pays 0.3 per epoch and a steal is not paid extra (issue 24: with the old
  # steal 2 / lost -2 / possession 0 the linear team avoided the ball, with-ball share 4-7%).
  rewards: {goal: 10.0, conceded: -10.0, steal: 0.0, lost: 0.0, attacker_progress: 1.0,
            defender_goal_side: 0.05, step: -0.01, possession: 0.3}
  # learners: shared                # sarsa-lambda: one learner per team (the default), or per-robot
                                    # (refused with the tabular algorithms, so left unset here)
  # tiles: {tilings: 8, distance: 0.4, angle_deg: 30, table_size: 131072}   # the default
  eval_episodes: 10
  checkpoints: 6
learning:
  algo: sarsa-lambda                # the tabular algorithms: worlds/confrontation_2v2_tabular.yaml
  alpha: 0.2                        # shared among the 16 x 8 active tiles
  gamma: 0.95
  lambda: 0.7                       # replacing traces
  epsilon: {start: 0.2, end: 0.05, decay: linear, episodes: 800}
  initial_q: 0.0
training: {episodes: 800}
