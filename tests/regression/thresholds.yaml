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
    iterations: 25              # the first half of the benchmark's 50 (175 attempts), for CI's time
    seed: 2016
    min_matching: 0.91          # measured 167/175 = 0.954 (0.912-0.977) at 649d5a9 (50 iterations: 330/350)
    min_overall: 0.48           # measured 62/107 = 0.579 (0.485-0.669) at 649d5a9 (planner failures left out, as the paper; 50: 124/219)
    min_overall_at_end: 0.42    # measured 55/107 = 0.514 (0.420-0.607) at 649d5a9 (50: 105/219)
    max_planner_failures: 80    # measured 68 of 175 (0.319-0.462) at 649d5a9 (the open hand meets a neighbour; 50: 131)
  - name: paper_cell_improved
    scene: scenes/paper_cell.yaml
    strategy: improved
    iterations: 25              # the first half of the benchmark's 50 (175 attempts), for CI's time
    seed: 2016
    min_matching: 0.97          # measured 175/175 = 1.000 (0.979-1.000) on 2026-12-22 with the derived place limits (50 iterations: 348/350, attempt by attempt 653abab's)
    min_overall: 0.91           # measured 167/175 = 0.954 (0.912-0.977) with them (50: 333/350)
    min_overall_at_end: 0.89    # measured 164/175 = 0.937 (0.891-0.965) with them (50: 326/350)
    max_planner_failures: 3     # measured 0 of 175 (0.000-0.021) with them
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
