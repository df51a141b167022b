// Aggregation of a sweep's results: per point the mean, standard error and 95% confidence interval
// (Student t) of the metrics over its completed runs; the best point; CSV and Markdown tables.
#pragma once

#include <string>
#include <vector>

#include "sweep.h"

namespace grl::sweep {

struct Stats {
  size_t n = 0;
  double mean = 0, se = 0, ci_low = 0, ci_high = 0;  // se and the CI are NaN for n < 2
};
Stats stats_of(const std::vector<double>& xs);
// The 0.975 quantile of Student's t distribution with `df` degrees of freedom.
double t975(size_t df);

struct PointSummary {
  const Point* point = nullptr;
  size_t completed = 0, failed = 0, pending = 0;
  Stats final, auc;
  std::vector<std::string> errors;  // "<run id>: <first line of error.txt>"
};

struct Summary {
  std::vector<PointSummary> points;
  int best = -1;  // index of the best point by the sweep's metric and goal (-1: none complete)
  size_t completed = 0, failed = 0, pending = 0;
  const Stats& metric(const PointSummary& p, const Sweep& s) const {
    return s.metric == "auc" ? p.auc : p.final;
  }
};

// Reads every run's result.yaml / error.txt.
Summary summarize(const Sweep& sweep);
std::string to_csv(const Sweep& sweep, const Summary& summary);
std::string to_markdown(const Sweep& sweep, const Summary& summary);
// A plot of the chosen metric (mean and 95% CI) against the first parameter, as SVG.
std::string to_svg(const Sweep& sweep, const Summary& summary);
// Writes <results>/summary.csv, summary.md and summary.svg (atomically).
void write_summary(const Sweep& sweep, const Summary& summary);

}  // namespace grl::sweep
