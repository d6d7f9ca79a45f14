# The conclusions of README.md ("## Findings"), each checked on this folder's tables by
# `mmbench check-claims results/contenders` (docs/findings.md); CI fails when one no longer holds.
findings:
  - id: standard-beat-c4
    text: "Tuned under the same budget, admittance and osc_hybrid are lower than C4 at the paper's gains in all seven scenarios, on at least 19 of 20 seeds each (Holm-adjusted Wilcoxon p below 0.05); so is parallel_fp in six, but at 1 s sway it is lower on 12 of 20 seeds only (p above 0.05)."
    data: paired.csv
    row: [scenario=low_dynamic, metric=rmse, a=admittance_tuned, b=C4]
    checks:
      - {row: [metric=rmse, a=admittance_tuned, b=C4], rows: 7, statistic: "a_better", at_least: 19}
      - {row: [metric=rmse, a=admittance_tuned, b=C4], rows: 7, statistic: "holm_p", below: 0.05}
      - {row: [metric=rmse, a=osc_hybrid_tuned, b=C4], rows: 7, statistic: "a_better", at_least: 19}
      - {row: [metric=rmse, a=osc_hybrid_tuned, b=C4], rows: 7, statistic: "holm_p", below: 0.05}
      - {row: [scenario=low_dynamic, metric=rmse, a=parallel_fp_tuned, b=C4], statistic: "a_better", at_least: 19}
      - {row: [scenario=low_dynamic, metric=rmse, a=parallel_fp_tuned, b=C4], statistic: "holm_p", below: 0.05}
      - {row: [scenario=high_dynamic, metric=rmse, a=parallel_fp_tuned, b=C4], statistic: "a_better", at_least: 19}
      - {row: [scenario=high_dynamic, metric=rmse, a=parallel_fp_tuned, b=C4], statistic: "holm_p", below: 0.05}
      - {row: [scenario=sway_2s, metric=rmse, a=parallel_fp_tuned, b=C4], statistic: "a_better", at_least: 19}
      - {row: [scenario=sway_2s, metric=rmse, a=parallel_fp_tuned, b=C4], statistic: "holm_p", below: 0.05}
      - {row: [scenario=yaw_2s, metric=rmse, a=parallel_fp_tuned, b=C4], statistic: "a_better", at_least: 19}
      - {row: [scenario=yaw_2s, metric=rmse, a=parallel_fp_tuned, b=C4], statistic: "holm_p", below: 0.05}
      - {row: [scenario=vibration, metric=rmse, a=parallel_fp_tuned, b=C4], statistic: "a_better", at_least: 19}
      - {row: [scenario=vibration, metric=rmse, a=parallel_fp_tuned, b=C4], statistic: "holm_p", below: 0.05}
      - {row: [scenario=stop_go, metric=rmse, a=parallel_fp_tuned, b=C4], statistic: "a_better", at_least: 19}
      - {row: [scenario=stop_go, metric=rmse, a=parallel_fp_tuned, b=C4], statistic: "holm_p", below: 0.05}
      - {row: [scenario=sway_1s, metric=rmse, a=parallel_fp_tuned, b=C4], statistic: "a_better", equals: "12"}
      - {row: [scenario=sway_1s, metric=rmse, a=parallel_fp_tuned, b=C4], statistic: "holm_p", above: 0.05}
  - id: ude-beats-standard-paper
    text: "In the paper's two scenarios C1_tuned (0.323 N low-, 0.385 N high-dynamic) is lower than each tuned standard controller on at least 18 of 20 seeds (Holm-adjusted p below 0.05), by 0.172 N (parallel_fp_tuned), 0.208 N (osc_hybrid_tuned) and 0.358 N (admittance_tuned) at low dynamic, and by 0.165, 0.295 and 0.526 N at high dynamic."
    data: paired.csv
    row: [scenario=low_dynamic, metric=rmse, a=parallel_fp_tuned, b=C1_tuned]
    checks:
      - {row: [scenario=low_dynamic, metric=rmse, a=parallel_fp_tuned, b=C1_tuned], statistic: "a_better", at_most: 2}
      - {row: [scenario=low_dynamic, metric=rmse, a=parallel_fp_tuned, b=C1_tuned], statistic: "holm_p", below: 0.05}
      - {row: [scenario=low_dynamic, metric=rmse, a=parallel_fp_tuned, b=C1_tuned], statistic: "mean", at_least: 0.1715, at_most: 0.1725}
      - {row: [scenario=low_dynamic, metric=rmse, a=osc_hybrid_tuned, b=C1_tuned], statistic: "a_better", at_most: 2}
      - {row: [scenario=low_dynamic, metric=rmse, a=osc_hybrid_tuned, b=C1_tuned], statistic: "holm_p", below: 0.05}
      - {row: [scenario=low_dynamic, metric=rmse, a=osc_hybrid_tuned, b=C1_tuned], statistic: "mean", at_least: 0.2075, at_most: 0.2085}
      - {row: [scenario=low_dynamic, metric=rmse, a=admittance_tuned, b=C1_tuned], statistic: "a_better", at_most: 2}
      - {row: [scenario=low_dynamic, metric=rmse, a=admittance_tuned, b=C1_tuned], statistic: "holm_p", below: 0.05}
      - {row: [scenario=low_dynamic, metric=rmse, a=admittance_tuned, b=C1_tuned], statistic: "mean", at_least: 0.3575, at_most: 0.3585}
      - {row: [scenario=high_dynamic, metric=rmse, a=parallel_fp_tuned, b=C1_tuned], statistic: "a_better", at_most: 2}
      - {row: [scenario=high_dynamic, metric=rmse, a=parallel_fp_tuned, b=C1_tuned], statistic: "holm_p", below: 0.05}
      - {row: [scenario=high_dynamic, metric=rmse, a=parallel_fp_tuned, b=C1_tuned], statistic: "mean", at_least: 0.1645, at_most: 0.1655}
      - {row: [scenario=high_dynamic, metric=rmse, a=osc_hybrid_tuned, b=C1_tuned], statistic: "a_better", at_most: 2}
      - {row: [scenario=high_dynamic, metric=rmse, a=osc_hybrid_tuned, b=C1_tuned], statistic: "holm_p", below: 0.05}
      - {row: [scenario=high_dynamic, metric=rmse, a=osc_hybrid_tuned, b=C1_tuned], statistic: "mean", at_least: 0.2945, at_most: 0.2955}
      - {row: [scenario=high_dynamic, metric=rmse, a=admittance_tuned, b=C1_tuned], statistic: "a_better", at_most: 2}
      - {row: [scenario=high_dynamic, metric=rmse, a=admittance_tuned, b=C1_tuned], statistic: "holm_p", below: 0.05}
      - {row: [scenario=high_dynamic, metric=rmse, a=admittance_tuned, b=C1_tuned], statistic: "mean", at_least: 0.5255, at_most: 0.5265}
      - {row: [scenario=low_dynamic, metric=rmse, a=parallel_fp_tuned, b=C1_tuned], statistic: "mean_b", at_least: 0.3225, at_most: 0.3235}
      - {row: [scenario=high_dynamic, metric=rmse, a=parallel_fp_tuned, b=C1_tuned], statistic: "mean_b", at_least: 0.3845, at_most: 0.3855}
  - id: sway-ok
    text: "Under 2 s sway none of the 20 runs of C1_tuned, C2_tuned or C1_full_tuned ends ok, while 20 of admittance_tuned's and 16 of parallel_fp_tuned's do; at 1 s sway admittance_tuned ends ok in 13 of 20 runs and no tuned UDE controller in more than 1."
    data: table.csv
    row: [scenario=sway_2s, controller=admittance_tuned, metric=rmse]
    checks:
      - {row: [scenario=sway_2s, controller=C1_tuned, metric=rmse], statistic: "n_ok", equals: "0"}
      - {row: [scenario=sway_2s, controller=C2_tuned, metric=rmse], statistic: "n_ok", equals: "0"}
      - {row: [scenario=sway_2s, controller=C1_full_tuned, metric=rmse], statistic: "n_ok", equals: "0"}
      - {row: [scenario=sway_2s, controller=admittance_tuned, metric=rmse], statistic: "n_ok", equals: "20"}
      - {row: [scenario=sway_2s, controller=parallel_fp_tuned, metric=rmse], statistic: "n_ok", equals: "16"}
      - {row: [scenario=sway_1s, controller=admittance_tuned, metric=rmse], statistic: "n_ok", equals: "13"}
      - {row: [scenario=sway_1s, controller=C1_tuned, metric=rmse], statistic: "n_ok", at_most: 1}
      - {row: [scenario=sway_1s, controller=C2_tuned, metric=rmse], statistic: "n_ok", at_most: 1}
      - {row: [scenario=sway_1s, controller=C1_full_tuned, metric=rmse], statistic: "n_ok", at_most: 1}
      - {row: [scenario=sway_1s, controller=C3_tuned, metric=rmse], statistic: "n_ok", at_most: 1}
  - id: c2-vs-c1-tuned
    text: "Tuned alike, the extended UDE is not shown to help: C2_tuned is lower than C1_tuned in the high-dynamic scenario on 16 of 20 seeds (-0.059 N, Holm-adjusted p below 0.05), and the two are not told apart in the low-dynamic one (Holm-adjusted p above 0.05)."
    data: paired.csv
    row: [scenario=high_dynamic, metric=rmse, a=C2_tuned, b=C1_tuned]
    checks:
      - {statistic: "a_better", equals: "16"}
      - {statistic: "mean", at_least: -0.0595, at_most: -0.0585}
      - {statistic: "holm_p", below: 0.05}
      - {row: [scenario=low_dynamic, metric=rmse, a=C2_tuned, b=C1_tuned], statistic: "holm_p", above: 0.05}
  - id: c1full-vs-c1-tuned
    text: "C1_full_tuned, feeding the net coupling forward, is lower than C1_tuned in the high-dynamic scenario on 17 of 20 seeds and under yaw on 20 of 20 (Holm-adjusted p below 0.05), by 0.031 N and 0.030 N."
    data: paired.csv
    row: [scenario=high_dynamic, metric=rmse, a=C1_full_tuned, b=C1_tuned]
    checks:
      - {statistic: "a_better", equals: "17"}
      - {statistic: "mean", at_least: -0.0315, at_most: -0.0305}
      - {statistic: "holm_p", below: 0.05}
      - {row: [scenario=yaw_2s, metric=rmse, a=C1_full_tuned, b=C1_tuned], statistic: "a_better", equals: "20"}
      - {row: [scenario=yaw_2s, metric=rmse, a=C1_full_tuned, b=C1_tuned], statistic: "mean", at_least: -0.0305, at_most: -0.0295}
      - {row: [scenario=yaw_2s, metric=rmse, a=C1_full_tuned, b=C1_tuned], statistic: "holm_p", below: 0.05}
  - id: c4-tuned-vs-c1
    text: "Tuning does not close C4's gap to the paper's C1 at its published gains in the paper's scenarios: C4_tuned's mean force RMSE is 1.116 N low- and 1.453 N high-dynamic, C1's 0.901 and 1.066 N, their 95 % intervals apart."
    data: table.csv
    row: [scenario=low_dynamic, controller=C4_tuned, metric=rmse]
    checks:
      - {statistic: "mean", at_least: 1.1155, at_most: 1.1165}
      - {statistic: "ci95", at_most: 0.045}
      - {row: [scenario=low_dynamic, controller=C1, metric=rmse], statistic: "mean", at_least: 0.9005, at_most: 0.9015}
      - {row: [scenario=low_dynamic, controller=C1, metric=rmse], statistic: "ci95", at_most: 0.063}
      - {row: [scenario=high_dynamic, controller=C4_tuned, metric=rmse], statistic: "mean", at_least: 1.4525, at_most: 1.4535}
      - {row: [scenario=high_dynamic, controller=C4_tuned, metric=rmse], statistic: "ci95", at_most: 0.077}
      - {row: [scenario=high_dynamic, controller=C1, metric=rmse], statistic: "mean", at_least: 1.0655, at_most: 1.0665}
      - {row: [scenario=high_dynamic, controller=C1, metric=rmse], statistic: "ci95", at_most: 0.085}
  - id: task-pd
    text: "The task-space PD, its force fed forward without feedback, ends none of its 140 runs ok, tuned: every one is degraded, in all seven scenarios."
    data: table.csv
    row: [controller=task_pd_tuned, metric=rmse]
    rows: 7
    checks:
      - {statistic: "n_ok", equals: "0"}
      - {statistic: "n_degraded", equals: "20"}
      - {statistic: "n_runs", equals: "20"}
  - id: c3-tuned-sway
    text: "C3_tuned diverges or fails in all 20 runs at 1 s sway, so it is not ranked there, while C3 at the paper's gains finishes all 20, none ok."
    data: table.csv
    row: [scenario=sway_1s, controller=C3_tuned, metric=rmse]
    checks:
      - {statistic: "n", equals: "0"}
      - {statistic: "ranked", equals: "false"}
      - {row: [scenario=sway_1s, controller=C3, metric=rmse], statistic: "n", equals: "20"}
      - {row: [scenario=sway_1s, controller=C3, metric=rmse], statistic: "n_ok", equals: "0"}
