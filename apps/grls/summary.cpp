#include "summary.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "grl/core/io.h"
#include "grl/core/text.h"
#include "run.h"

namespace grl::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string num(double x, int digits) {
  if (std::isnan(x)) return "";
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.*g", digits, x);
  return buf;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string first_line(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string metric_meaning(const Sweep& s) {
  if (s.metric == "auc") return "area under the learning curve per reported episode (mean return)";
  return "mean return over the last " + num(s.fraction * 100, 6) + "% of reported episodes";
}

}  // namespace

double t975(size_t df) {
  static const double table[] = {
      kNaN,        12.706204736, 4.302652730, 3.182446305, 2.776445105, 2.570581836, 2.446911851,
      2.364624252, 2.306004135,  2.262157163, 2.228138852, 2.200985160, 2.178812830, 2.160368656,
      2.144786688, 2.131449546,  2.119905299, 2.109815578, 2.100922040, 2.093024054, 2.085963447,
      2.079613845, 2.073873068,  2.068657610, 2.063898562, 2.059538553, 2.055529439, 2.051830516,
      2.048407142, 2.045229642,  2.042272456};
  if (df < sizeof(table) / sizeof(table[0])) return table[df];
  // Cornish-Fisher expansion around the normal quantile; error below 1e-6 beyond 30.
  const double z = 1.959963984540054, n = static_cast<double>(df);
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

Stats stats_of(const std::vector<double>& xs) {
  Stats s;
  s.n = xs.size();
  if (s.n == 0) {
    s.mean = s.se = s.ci_low = s.ci_high = kNaN;
    return s;
  }
  double sum = 0;
  for (double x : xs) sum += x;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n < 2) {
    s.se = s.ci_low = s.ci_high = kNaN;
    return s;
  }
  double ss = 0;
  for (double x : xs) ss += (x - s.mean) * (x - s.mean);
  const double sd = std::sqrt(ss / static_cast<double>(s.n - 1));
  s.se = sd / std::sqrt(static_cast<double>(s.n));
  const double h = t975(s.n - 1) * s.se;
  s.ci_low = s.mean - h;
  s.ci_high = s.mean + h;
  return s;
}

Summary summarize(const Sweep& sweep) {
  Summary sum;
  std::vector<std::vector<double>> finals(sweep.points.size()), aucs(sweep.points.size());
  sum.points.resize(sweep.points.size());
  for (size_t i = 0; i < sweep.points.size(); ++i) sum.points[i].point = &sweep.points[i];
  for (const Run& run : sweep.expanded) {
    PointSummary& ps = sum.points[run.point];
    switch (state(run)) {
      case RunState::kDone: {
        const YAML::Node r = YAML::LoadFile(run.dir + "/result.yaml");
        finals[run.point].push_back(r["final"].as<double>());
        aucs[run.point].push_back(r["auc"].as<double>());
        ++ps.completed;
        ++sum.completed;
        break;
      }
      case RunState::kFailed:
        ps.errors.push_back(run.id + ": " + first_line(run.dir + "/error.txt"));
        ++ps.failed;
        ++sum.failed;
        break;
      case RunState::kPending:
        ++ps.pending;
        ++sum.pending;
        break;
    }
  }
  for (size_t i = 0; i < sum.points.size(); ++i) {
    sum.points[i].final = stats_of(finals[i]);
    sum.points[i].auc = stats_of(aucs[i]);
    if (sum.points[i].completed == 0) continue;
    const double m = sum.metric(sum.points[i], sweep).mean;
    if (sum.best < 0) {
      sum.best = static_cast<int>(i);
      continue;
    }
    const double b = sum.metric(sum.points[static_cast<size_t>(sum.best)], sweep).mean;
    if (sweep.goal == "max" ? m > b : m < b) sum.best = static_cast<int>(i);
  }
  return sum;
}

std::string to_csv(const Sweep& sweep, const Summary& summary) {
  std::ostringstream os;
  os << "point";
  for (const auto& p : sweep.parameters) os << ',' << csv_field(p.path);
  os << ",runs,completed,failed";
  for (const char* m : {"final", "auc"}) {
    os << ',' << m << "_mean," << m << "_se," << m << "_ci95_low," << m << "_ci95_high";
  }
  os << ",best\n";
  for (size_t i = 0; i < summary.points.size(); ++i) {
    const PointSummary& ps = summary.points[i];
    os << ps.point->id;
    for (const auto& [path, value] : ps.point->overrides) os << ',' << csv_field(value);
    os << ',' << sweep.runs << ',' << ps.completed << ',' << ps.failed;
    for (const Stats* s : {&ps.final, &ps.auc}) {
      os << ',' << num(s->mean, 10) << ',' << num(s->se, 10) << ',' << num(s->ci_low, 10) << ','
         << num(s->ci_high, 10);
    }
    os << ',' << (static_cast<int>(i) == summary.best ? 1 : 0) << '\n';
  }
  return os.str();
}

std::string to_markdown(const Sweep& sweep, const Summary& summary) {
  std::ostringstream os;
  os << "# Sweep " << sweep.name << "\n\n";
  os << "Base configuration: ";
  for (size_t i = 0; i < sweep.base.size(); ++i)
    os << (i ? ", " : "") << '`' << sweep.base[i] << '`';
  os << "  \nMetric: `" << sweep.metric << "`, the " << metric_meaning(sweep)
     << " (goal: " << sweep.goal << "); the other metric is shown for reference.  \n";
  os << sweep.points.size() << " points x " << sweep.runs << " runs: " << summary.completed
     << " completed, " << summary.failed << " failed, " << summary.pending << " pending.\n\n";
  os << "| point |";
  for (const auto& p : sweep.parameters) os << ' ' << md_cell(p.path) << " |";
  const std::string other = sweep.metric == "auc" ? "final" : "auc";
  os << " runs | " << sweep.metric << " mean | SE | 95% CI | " << other << " mean |\n|---|";
  for (size_t i = 0; i < sweep.parameters.size(); ++i) os << "---|";
  os << "---:|---:|---:|---|---:|\n";
  for (size_t i = 0; i < summary.points.size(); ++i) {
    const PointSummary& ps = summary.points[i];
    const Stats& m = summary.metric(ps, sweep);
    const Stats& o = sweep.metric == "auc" ? ps.final : ps.auc;
    const bool best = static_cast<int>(i) == summary.best;
    os << "| " << (best ? "**" + ps.point->id + "**" : ps.point->id) << " |";
    for (const auto& [path, value] : ps.point->overrides) os << ' ' << md_cell(value) << " |";
    os << ' ' << ps.completed;
    if (ps.failed) os << " (+" << ps.failed << " failed)";
    os << " | " << num(m.mean, 6) << " | " << num(m.se, 4) << " | ";
    if (!std::isnan(m.ci_low)) os << '[' << num(m.ci_low, 6) << ", " << num(m.ci_high, 6) << ']';
    os << " | " << num(o.mean, 6) << " |\n";
  }
  os << '\n';
  if (summary.best >= 0) {
    const PointSummary& ps = summary.points[static_cast<size_t>(summary.best)];
    const Stats& m = summary.metric(ps, sweep);
    os << "Best point: **" << ps.point->id << "**";
    std::vector<std::string> kv;
    for (const auto& [path, value] : ps.point->overrides) kv.push_back(path + "=" + value);
    if (!kv.empty()) os << " (" << text::join(kv, ", ") << ")";
    os << ", " << sweep.metric << " " << num(m.mean, 6);
    if (!std::isnan(m.ci_low)) {
      os << ", 95% CI [" << num(m.ci_low, 6) << ", " << num(m.ci_high, 6) << "]";
    }
    os << " over " << m.n << " runs.\n";
  } else {
    os << "No point has a completed run yet.\n";
  }
  bool any = false;
  for (const auto& ps : summary.points) {
    for (const auto& e : ps.errors) {
      if (!any) os << "\n## Failed runs\n\n";
      any = true;
      os << "- " << md_cell(e) << '\n';
    }
  }
  return os.str();
}

void write_summary(const Sweep& sweep, const Summary& summary) {
  write_file_atomically(sweep.results + "/summary.csv", to_csv(sweep, summary));
  write_file_atomically(sweep.results + "/summary.md", to_markdown(sweep, summary));
  write_file_atomically(sweep.results + "/summary.svg", to_svg(sweep, summary));
}

}  // namespace grl::sweep
