# pitch's own golden-path regression test (run by ctest through `pitch check`; docs/checks.md):
# the paper's two ball-finding grids, 402 and 1602 areas, 10 seeds each. Every seed's greedy
# path reaches the ball on the optimal path and equals its stored golden path; seed 1's greedy
# trajectory stays within 1 cm of its golden and its table's greedy actions are unchanged.
# Rewrite the goldens after an intended change: pitch check tests/checks/ball_finding.yaml
# --update-golden.
checks:
  - name: ball_finding_402
    world: ../../worlds/ball_finding_402.yaml
    set: {training.episodes: 40}
    seeds: {first: 1, count: 10}
    expect:
      - {figure: greedy_success, equals: 1, seeds: 9}
      - {figure: greedy_steps, at_most: optimal_steps, seeds: 9}
      - {converged_by: 30, seeds: 9}
      - {figure: successes, interval_low_at_least: 30}
      - {golden_path: "golden/ball_finding_402_s{seed}.path"}
      - {golden_trajectory: golden/ball_finding_402_s1.trajectory, within: 0.01}
      - {golden_table: golden/ball_finding_402_s1.table, max_differing: 0}
  - name: ball_finding_1602
    world: ../../worlds/ball_finding_1602.yaml
    set: {training.episodes: 40}
    seeds: {first: 1, count: 10}
    expect:
      - {figure: greedy_success, equals: 1, seeds: 9}
      - {figure: greedy_steps, at_most: optimal_steps, seeds: 9}
      - {converged_by: 30, seeds: 9}
      - {golden_path: "golden/ball_finding_1602_s{seed}.path"}
      - {golden_trajectory: golden/ball_finding_1602_s1.trajectory, within: 0.01}
