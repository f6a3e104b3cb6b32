# The CI regression gate (ctest label "regression", run by .ci/run through tools/test): a short
# benchmark per case, fixed seed, whose rates must stay at or above these floors (planner failures
# at or below their ceiling). The runs are deterministic (same scene, seed and build give the same
# summary.json), so a floor a little below the measured value leaves room only for honest changes
# of behaviour; raise a floor when a change raises the rate. Each comment: the value measured and
# where. min_overall_at_end (optional): the floor of overall_at_end, the parts still in their
# pockets at the end of each iteration. docs/benchmark.md "## The regression gate" says how to
# update them; docs/experiments.md has the earlier measurements.
cases:
  - name: paper_cell_paper
    scene: scenes/paper_cell.yaml
    strategy: paper
    iterations: 3
    seed: 2016
    min_matching: 0.95          # measured 21/21 = 1.00 at 4ed76b6
    min_overall: 0.35           # measured 4/9 = 0.44 at 4ed76b6 (50 iterations: 124/218 = 0.57; planner failures left out, as the paper)
    min_overall_at_end: 0.30    # measured 3/9 = 0.33 at 4ed76b6 (50 iterations: 107/218 = 0.49)
    max_planner_failures: 14    # measured 12 of 21 at 4ed76b6 (the open hand meets a neighbour)
  - name: paper_cell_improved
    scene: scenes/paper_cell.yaml
    strategy: improved
    iterations: 6               # 3 were too few to tell changes apart (docs/experiments.md)
    seed: 2016
    min_matching: 0.95          # measured 42/42 = 1.00 at 4ed76b6
    min_overall: 0.85           # measured 42/42 = 1.00 at 4ed76b6 (50 iterations: 341/350 = 0.97)
    min_overall_at_end: 0.85    # measured 41/42 = 0.98 at 4ed76b6 (50 iterations: 332/350 = 0.95)
    max_planner_failures: 3     # measured 0 of 42 at 4ed76b6
  - name: other_parts_improved  # not the paper's parts: the system is object agnostic
    scene: tests/scenes/other_parts.yaml
    strategy: improved
    iterations: 4               # 2 were too few to tell changes apart (6f48de2, docs/experiments.md)
    seed: 11                    # the scene's own seed
    min_matching: 0.90          # measured 20/20 = 1.00 at 4ed76b6
    min_overall: 0.60           # measured 14/20 = 0.70 at 4ed76b6 (12 iterations: 46/60 = 0.77)
    min_overall_at_end: 0.60    # measured 13/20 = 0.65 at 4ed76b6 (12 iterations: 42/60 = 0.70)
    max_planner_failures: 2     # measured 0 of 20 at 4ed76b6
