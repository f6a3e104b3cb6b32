# The CI regression gate (ctest label "regression", run by .ci/run through tools/test): the
# benchmark's own protocol per case, fixed seed, whose rates must stay at or above these floors
# (planner failures at or below their ceiling). The runs are deterministic (same scene, seed and
# build give the same summary.json); each floor sits at the lower end of the measured rate's
# Wilson 95 % interval (the ceiling at the upper end), which is what the case's noise allows: a
# change that moves a rate past it is a change of behaviour, not chance. Each comment: the value
# measured and where. min_overall_at_end (optional): the floor of overall_at_end, the parts still
# in their pockets at the end of each iteration. suite_sets (optional): the case is a `kittwin
# suite` of that many generated sets from set seed `seed` (the rate: placed of all attempts,
# planner failures counted as failures). docs/benchmark.md "## The regression gate" says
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
    min_matching: 0.97          # measured 348/350 = 0.994 (0.979-0.998) at 653abab (and 649d5a9)
    min_overall: 0.92           # measured 333/350 = 0.951 (0.924-0.969) at 653abab (and 649d5a9)
    min_overall_at_end: 0.90    # measured 326/350 = 0.931 (0.900-0.953) at 653abab
    max_planner_failures: 3     # measured 0 of 350 at 653abab
  - name: other_parts_improved  # not the paper's parts: the system is object agnostic
    scene: tests/scenes/other_parts.yaml
    strategy: improved
    iterations: 4               # 2 were too few to tell changes apart (6f48de2, docs/experiments.md)
    seed: 11                    # the scene's own seed
    min_matching: 0.90          # measured 20/20 = 1.00 at 653abab
    min_overall: 0.76           # measured 19/20 = 0.95 (0.76-0.99) at 653abab (20 iterations: 96/100; 649d5a9: 18/20)
    min_overall_at_end: 0.76    # measured 19/20 = 0.95 (0.76-0.99) at 653abab (20 iterations: 95/100)
    max_planner_failures: 2     # measured 0 of 20 at 653abab
  - name: generated_sets_improved  # parts nobody tuned on: the first two sets of the evaluation split
    scene: scenes/paper_cell.yaml
    strategy: improved
    suite_sets: 2               # set seeds 9000 and 9001, 7 mixed parts each (docs/benchmark.md)
    seed: 9000
    iterations: 2               # 28 attempts; the same as the first 2 iterations of the headline suite
    min_matching: 0.82          # measured 27/28 = 0.964 (0.823-0.994) at 653abab
    min_overall: 0.68           # measured 24/28 = 0.857 (0.685-0.943) at 653abab (planner failures count)
    max_planner_failures: 4     # measured 1 of 28 (0.006-0.177) at 653abab
