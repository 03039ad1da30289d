# The paper's unshaped ball-finding task (no progress shaping, initial values 0, constant alpha
# 0.5), converted from the former GoogleTest golden-path tests: SARSA seed 1 on 402 areas after
# 150 episodes, and on 1602 areas with the ball 0.5 m from the start, seed 5, after 40 episodes,
# reach the ball on the optimal path and keep their golden greedy paths.
checks:
  - name: ball_finding_402_unshaped
    world: ../../worlds/ball_finding_402.yaml
    set:
      training.episodes: 150
      experiment.rewards.progress: 0
      learning.initial_q: 0
      learning.alpha: 0.5
    seeds: [1]
    expect:
      - {figure: greedy_success, equals: 1}
      - {figure: greedy_steps, equals: optimal_steps}
      - {golden_path: golden/ball_finding_402_unshaped_s1.path}
  - name: ball_finding_1602_unshaped_near
    world: ../../worlds/ball_finding_1602.yaml
    set:
      training.episodes: 40
      experiment.rewards.progress: 0
      experiment.ball.position: [-0.7, -0.4]
      learning.initial_q: 0
      learning.alpha: 0.5
    seeds: [5]
    expect:
      - {figure: greedy_success, equals: 1}
      - {figure: greedy_steps, equals: optimal_steps}
      - {golden_path: golden/ball_finding_1602_unshaped_near_s5.path}
