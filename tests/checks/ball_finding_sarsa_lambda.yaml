# sarsa-lambda (the linear learner over unit tiles) on ball finding, 402 areas, 10 seeds, run by
# ctest through `pitch check` (docs/checks.md): with lambda 0.5 on the shipped shaped task the
# greedy path reaches the ball for every seed, on the optimal path for 9 of 10 after 40
# episodes, and 8 of 10 have converged by episode 30 (seeds 4 and 8 later: 9/10 converge within
# 200 episodes in worlds/sweeps/ball_finding_sarsa_lambda.yaml); with lambda 0.9 it reaches the
# ball for every seed, often on a longer path.
checks:
  - name: ball_finding_402_sarsa_lambda_0.5
    world: ../../worlds/ball_finding_402.yaml
    set: {training.episodes: 40, learning.algo: sarsa-lambda, learning.lambda: 0.5}
    seeds: {first: 1, count: 10}
    expect:
      - {figure: greedy_success, equals: 1, seeds: 10}
      - {figure: greedy_steps, at_most: optimal_steps, seeds: 9}
      - {converged_by: 30, seeds: 8}
  - name: ball_finding_402_sarsa_lambda_0.9
    world: ../../worlds/ball_finding_402.yaml
    set: {training.episodes: 40, learning.algo: sarsa-lambda, learning.lambda: 0.9}
    seeds: {first: 1, count: 10}
    expect:
      - {figure: greedy_success, equals: 1, seeds: 10}
