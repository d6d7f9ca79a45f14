// The ablation's tables in the paper's layout: rows C4, C3, C2, C1; per scenario the force
// tracking RMSE, MAE and SSE, mean over the seeds, with the improvement over C4 in brackets; and
// the same with mean +- std and 95 % confidence intervals. Diverged runs are left out of every
// mean and counted in the table; degraded runs are averaged and their cells marked; a run whose
// metric is null (too little of its window recorded) is counted as n/a.
#pragma once

#include <string>
#include <vector>

#include "batch/ablation.h"

namespace mmbench {

// Statistics of one metric over one cell's runs that did not diverge and have the metric.
struct CellStats {
  int n = 0;                                 // values averaged
  int diverged = 0;                          // runs left out: diverged
  int degraded = 0;                          // of the n, runs that ended degraded
  int missing = 0;                           // runs left out: the metric is null
  double mean = 0.0, std = 0.0, ci95 = 0.0;  // ci95: half-width of the 95 % interval (Student t)
};

// The statistics of `values`: n, mean, std and ci95; the counts of runs left out are 0.
CellStats Stats(const std::vector<double>& values);

// metric: "rmse", "mae", "sse" (signed) or "sse_abs" (|SSE| per run) of the normal force
Metric ForceMetric(const RunMetrics& m, const std::string& metric);
CellStats Cell(const Ablation& a, const std::string& scenario, const std::string& controller,
               const std::string& metric);

// The two-sided 95 % quantile of Student's t for `dof` degrees of freedom (the normal's
// beyond 30).
double StudentT975(int dof);

// The improvement of `value` over `baseline` in percent of |baseline|, on magnitudes.
double Improvement(double value, double baseline);

// `x` with `digits` decimals, as printf's %.*f.
std::string Fixed(double x, int digits);

// `text` as a CSV field: quoted, quotes doubled, when it holds a comma, a quote or a newline.
std::string CsvField(const std::string& text);

std::string TableMarkdown(const Ablation& a);
std::string TableCsv(const Ablation& a);
std::string TableLatex(const Ablation& a);

}  // namespace mmbench
