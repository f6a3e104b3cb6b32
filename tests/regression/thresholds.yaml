# The CI regression gate (ctest label "regression", run by .ci/run through tools/test): the
# benchmark's own protocol per case, fixed seed, whose rates must stay at or above these floors
# (planner failures at or below their ceiling). The runs are deterministic (same scene, seed and
# build give the same summary.json); each floor sits at the lower end of the measured rate's
# Wilson 95 % interval (the ceiling at the upper end), which is what the case's noise allows: a
# change that moves a rate past it is a change of behaviour, not chance. Each comment: the value
# measured and where. min_overall_at_end (optional): the floor of overall_at_end, the parts still
# in their pockets at the end of each iteration. docs/benchmark.md "## The regression gate" says
# how to update them; docs/experiments.md has the earlier measurements.
cases:
  - name: paper_cell_paper
    scene: scenes/paper_cell.yaml
    strategy: paper
    iterations: 50              # the benchmark's protocol, 350 attempts
    seed: 2016
    min_matching: 0.91          # measured 330/350 = 0.943 (0.913-0.963) at 649d5a9
    min_overall: 0.50           # measured 124/219 = 0.566 (0.500-0.630) at 649d5a9 (planner failures left out, as the paper)
    min_overall_at_end: 0.41    # measured 105/219 = 0.479 (0.414-0.545) at 649d5a9
    max_planner_failures: 149   # measured 131 of 350 (0.325-0.426) at 649d5a9 (the open hand meets a neighbour)
  - name: paper_cell_improved
    scene: scenes/paper_cell.yaml
    strategy: improved
    iterations: 50              # the benchmark's protocol, 350 attempts
    seed: 2016
    min_matching: 0.97          # measured 348/350 = 0.994 (0.979-0.998) at 649d5a9
    min_overall: 0.92           # measured 333/350 = 0.951 (0.924-0.970) at 649d5a9
    min_overall_at_end: 0.90    # measured 327/350 = 0.934 (0.903-0.956) at 649d5a9
    max_planner_failures: 3     # measured 0 of 350 at 649d5a9
  - name: other_parts_improved  # not the paper's parts: the system is object agnostic
    scene: tests/scenes/other_parts.yaml
    strategy: improved
    iterations: 4               # 2 were too few to tell changes apart (6f48de2, docs/experiments.md)
    seed: 11                    # the scene's own seed
    min_matching: 0.90          # measured 20/20 = 1.00 at 649d5a9
    min_overall: 0.65           # measured 18/20 = 0.90 (0.70-0.97) at 649d5a9 (12 iterations: 49/59 = 0.83)
    min_overall_at_end: 0.60    # measured 17/20 = 0.85 at 649d5a9 (12 iterations: 47/59 = 0.80)
    max_planner_failures: 2     # measured 0 of 20 at 649d5a9
