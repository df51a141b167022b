// summary.svg: the chosen metric of every point with its 95% confidence interval, against the
// first varied parameter (numeric values on a linear or, for wide positive ranges, log axis;
// other values evenly spaced), one line per combination of the other parameters.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "grl/core/text.h"
#include "summary.h"

namespace grl::sweep {
namespace {

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", x);
  return buf;
}

std::string label(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", x);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string to_svg(const Sweep& sweep, const Summary& summary) {
  const double W = 720, H = 440, left = 80, right = 200, top = 40, bottom = 60;
  const double pw = W - left - right, ph = H - top - bottom;
  // x positions: the first parameter's values.
  std::vector<std::string> xs;
  for (const auto& p : sweep.points) {
    const std::string v = p.overrides.empty() ? "" : p.overrides[0].second;
    if (std::find(xs.begin(), xs.end(), v) == xs.end()) xs.push_back(v);
  }
  bool numeric = !xs.empty() && !xs[0].empty();
  std::vector<double> xv;
  for (const auto& v : xs) {
    double d;
    numeric = numeric && text::parse_double(v, &d);
    xv.push_back(numeric ? d : 0);
  }
  double xmin = 0, xmax = 1;
  bool logx = false;
  if (numeric && xs.size() > 1) {
    xmin = *std::min_element(xv.begin(), xv.end());
    xmax = *std::max_element(xv.begin(), xv.end());
    logx = xmin > 0 && xmax / xmin > 20;
    if (logx) {
      xmin = std::log10(xmin);
      xmax = std::log10(xmax);
    }
  }
  // Positions inset by 5% so that points and intervals stay off the frame.
  auto xpos = [&](size_t i) {
    double f = 0.5;
    if (xs.size() > 1) {
      if (!numeric || xmax == xmin) {
        f = static_cast<double>(i) / (static_cast<double>(xs.size()) - 1.0);
      } else {
        f = ((logx ? std::log10(xv[i]) : xv[i]) - xmin) / (xmax - xmin);
      }
    }
    return left + pw * (0.05 + 0.9 * f);
  };

  // y range over the means and intervals.
  double ymin = INFINITY, ymax = -INFINITY;
  for (const auto& ps : summary.points) {
    const Stats& s = summary.metric(ps, sweep);
    if (ps.completed == 0) continue;
    for (double y : {s.mean, s.ci_low, s.ci_high}) {
      if (std::isfinite(y)) {
        ymin = std::min(ymin, y);
        ymax = std::max(ymax, y);
      }
    }
  }
  if (!std::isfinite(ymin)) ymin = 0, ymax = 1;
  if (ymax == ymin) ymin -= 1, ymax += 1;
  const double pad = 0.05 * (ymax - ymin);
  ymin -= pad;
  ymax += pad;
  auto ypos = [&](double y) { return top + ph * (ymax - y) / (ymax - ymin); };

  // Series: the values of the other parameters.
  std::map<std::string, std::vector<size_t>> series;
  std::vector<std::string> order;
  for (size_t i = 0; i < sweep.points.size(); ++i) {
    std::vector<std::string> kv;
    for (size_t k = 1; k < sweep.points[i].overrides.size(); ++k) {
      const auto& o = sweep.points[i].overrides[k];
      kv.push_back(o.first.substr(o.first.rfind('/') + 1) + "=" + o.second);
    }
    const std::string key = text::join(kv, ", ");
    if (!series.count(key)) order.push_back(key);
    series[key].push_back(i);
  }
  static const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                 "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
     << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
     << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
     << "<text x=\"" << left << "\" y=\"22\" font-size=\"14\">" << escape(sweep.name) << ": "
     << sweep.metric << " (mean and 95% CI over runs)</text>\n"
     << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
     << "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (int t = 0; t <= 4; ++t) {
    const double y = ymin + (ymax - ymin) * t / 4;
    os << "<text x=\"" << fmt(left - 6) << "\" y=\"" << fmt(ypos(y) + 4)
       << "\" text-anchor=\"end\">" << label(y) << "</text>\n";
  }
  for (size_t i = 0; i < xs.size(); ++i) {
    os << "<text x=\"" << fmt(xpos(i)) << "\" y=\"" << fmt(top + ph + 16)
       << "\" text-anchor=\"middle\">" << escape(xs[i]) << "</text>\n";
  }
  const std::string xname = sweep.parameters.empty() ? "point" : sweep.parameters[0].path;
  os << "<text x=\"" << fmt(left + pw / 2) << "\" y=\"" << fmt(H - 18)
     << "\" text-anchor=\"middle\">" << escape(xname) << (logx ? " (log scale)" : "")
     << "</text>\n";
  for (size_t s = 0; s < order.size(); ++s) {
    const char* color = colors[s % 8];
    std::vector<std::pair<double, double>> line;
    for (size_t i : series[order[s]]) {
      const PointSummary& ps = summary.points[i];
      const Stats& st = summary.metric(ps, sweep);
      if (ps.completed == 0) continue;
      const std::string v =
          sweep.points[i].overrides.empty() ? "" : sweep.points[i].overrides[0].second;
      const size_t xi = static_cast<size_t>(std::find(xs.begin(), xs.end(), v) - xs.begin());
      // Series side by side (a few pixels apart) so that their intervals do not hide each other.
      const double shift =
          4.0 * (static_cast<double>(s) - (static_cast<double>(order.size()) - 1) / 2);
      const double x = xpos(xi) + shift, y = ypos(st.mean);
      line.emplace_back(x, y);
      if (std::isfinite(st.ci_low)) {
        os << "<line x1=\"" << fmt(x) << "\" x2=\"" << fmt(x) << "\" y1=\"" << fmt(ypos(st.ci_low))
           << "\" y2=\"" << fmt(ypos(st.ci_high)) << "\" stroke=\"" << color << "\"/>\n";
      }
      os << "<circle cx=\"" << fmt(x) << "\" cy=\"" << fmt(y) << "\" r=\""
         << (static_cast<int>(i) == summary.best ? 5 : 3) << "\" fill=\"" << color << "\"/>\n";
    }
    std::sort(line.begin(), line.end());
    if (line.size() > 1) {
      os << "<polyline fill=\"none\" stroke=\"" << color << "\" points=\"";
      for (const auto& [x, y] : line) os << fmt(x) << ',' << fmt(y) << ' ';
      os << "\"/>\n";
    }
    if (!order[s].empty() && s < 16) {
      const double ly = top + 10 + 18.0 * static_cast<double>(s);
      os << "<rect x=\"" << fmt(left + pw + 12) << "\" y=\"" << fmt(ly - 8)
         << "\" width=\"10\" height=\"10\" fill=\"" << color << "\"/><text x=\""
         << fmt(left + pw + 28) << "\" y=\"" << fmt(ly + 1) << "\">" << escape(order[s])
         << "</text>\n";
    }
  }
  os << "</svg>\n";
  return os.str();
}

}  // namespace grl::sweep
