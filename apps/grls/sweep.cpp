#include "sweep.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "grl/core/errors.h"
#include "grl/core/text.h"
#include "grl/core/tree.h"

namespace grl::sweep {
namespace {

namespace fs = std::filesystem;

// A small counter-based generator: the same numbers on every platform (std distributions are not).
struct SplitMix {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

uint64_t mix(uint64_t x) { return SplitMix{x}.next(); }

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& message,
                         const std::string& hint = "") const {
    SourceLocation loc{file_, 0, 0};
    if (node.IsDefined() && node.Mark().line >= 0) {
      loc.line = node.Mark().line + 1;
      loc.column = node.Mark().column + 1;
    }
    throw ConfigError(message, key, loc, hint);
  }

  std::string kind(const YAML::Node& n) const {
    if (n.IsScalar()) return "the value '" + n.Scalar() + "'";
    if (n.IsSequence()) return "a list";
    if (n.IsMap()) return "a map";
    return "nothing";
  }

  double number(const YAML::Node& n, const std::string& key) const {
    double d;
    if (!n.IsScalar() || !text::parse_double(text::trim(n.Scalar()), &d) || !std::isfinite(d)) {
      fail(n, key, "expected a number, found " + kind(n));
    }
    return d;
  }

  int64_t integer(const YAML::Node& n, const std::string& key, int64_t min) const {
    const double d = number(n, key);
    if (d != std::floor(d) || d < static_cast<double>(min) || d > 1e15) {
      fail(n, key, "expected an integer >= " + std::to_string(min) + ", found " + kind(n));
    }
    return static_cast<int64_t>(d);
  }

  std::string string(const YAML::Node& n, const std::string& key,
                     const std::vector<std::string>& options = {}) const {
    if (!n.IsScalar()) fail(n, key, "expected a string, found " + kind(n));
    const std::string s = n.Scalar();
    if (!options.empty() && std::find(options.begin(), options.end(), s) == options.end()) {
      fail(n, key, "expected one of " + text::join(options, ", ") + ", found '" + s + "'",
           text::did_you_mean(s, options));
    }
    return s;
  }

  // A configuration value as YAML text (scalars as written, lists and maps in flow style).
  std::string value(const YAML::Node& n) const {
    if (n.IsScalar()) return n.Scalar();
    YAML::Emitter out;
    out << YAML::Flow << n;
    return out.c_str();
  }

  // [a, b, c] of exactly `count` numbers.
  std::vector<double> numbers(const YAML::Node& n, const std::string& key, size_t count,
                              const std::string& meaning) const {
    if (!n.IsSequence() || n.size() != count) {
      fail(n, key, "expected " + meaning + ", found " + kind(n));
    }
    std::vector<double> out;
    for (size_t i = 0; i < count; ++i) out.push_back(number(n[i], key));
    return out;
  }

  Parameter parameter(const std::string& path, const YAML::Node& spec) const {
    Parameter p;
    p.path = path;
    const std::string key = "parameters/" + path;
    if (spec.IsSequence()) {
      for (const auto& v : spec) p.values.push_back(value(v));
    } else if (spec.IsMap()) {
      if (spec.size() != 1)
        fail(spec, key,
             "expected one of values, range, linear, log, uniform, "
             "log_uniform, integer, choice");
      const std::string how = spec.begin()->first.Scalar();
      const YAML::Node arg = spec.begin()->second;
      const std::string k = key + "/" + how;
      if (how == "values") {
        if (!arg.IsSequence()) fail(arg, k, "expected a list of values, found " + kind(arg));
        for (const auto& v : arg) p.values.push_back(value(v));
      } else if (how == "range") {
        const auto r = numbers(arg, k, 3, "[from, to, step]");
        if (r[2] == 0 || (r[1] - r[0]) / r[2] < 0) {
          fail(arg, k,
               "expected a step that leads from " + format_number(r[0]) + " to " +
                   format_number(r[1]) + ", found " + format_number(r[2]));
        }
        const double n = std::floor((r[1] - r[0]) / r[2] + 1e-9);
        if (n > 1e6) fail(arg, k, "expected at most a million values");
        for (int64_t i = 0; i <= static_cast<int64_t>(n); ++i) {
          p.values.push_back(format_number(r[0] + static_cast<double>(i) * r[2]));
        }
      } else if (how == "linear" || how == "log") {
        const auto r = numbers(arg, k, 3, "[from, to, count]");
        if (r[2] < 1 || r[2] != std::floor(r[2]) || r[2] > 1e6) {
          fail(arg, k, "expected a whole count >= 1, found " + format_number(r[2]));
        }
        if (how == "log" && (r[0] <= 0 || r[1] <= 0)) {
          fail(arg, k,
               "expected positive bounds for a log range, found [" + format_number(r[0]) + ", " +
                   format_number(r[1]) + "]");
        }
        const int64_t n = static_cast<int64_t>(r[2]);
        for (int64_t i = 0; i < n; ++i) {
          const double t = n == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(n - 1);
          const double x = how == "linear"
                               ? r[0] + t * (r[1] - r[0])
                               : std::exp(std::log(r[0]) + t * (std::log(r[1]) - std::log(r[0])));
          p.values.push_back(format_number(x));
        }
      } else if (how == "uniform" || how == "log_uniform" || how == "integer") {
        const auto r = numbers(arg, k, 2, "[low, high]");
        if (r[1] < r[0]) fail(arg, k, "expected low <= high");
        if (how == "log_uniform" && r[0] <= 0) fail(arg, k, "expected positive bounds");
        if (how == "integer" && (r[0] != std::floor(r[0]) || r[1] != std::floor(r[1]))) {
          fail(arg, k, "expected whole bounds");
        }
        p.random = how;
        p.low = r[0];
        p.high = r[1];
      } else if (how == "choice") {
        if (!arg.IsSequence() || arg.size() == 0) {
          fail(arg, k, "expected a non-empty list of values, found " + kind(arg));
        }
        p.random = how;
        for (const auto& v : arg) p.choices.push_back(value(v));
      } else {
        const std::vector<std::string> kinds = {"values",  "range",       "linear",  "log",
                                                "uniform", "log_uniform", "integer", "choice"};
        fail(spec, key, "expected one of " + text::join(kinds, ", ") + ", found '" + how + "'",
             text::did_you_mean(how, kinds));
      }
    } else {
      p.values.push_back(value(spec));
    }
    if (p.random.empty() && p.values.empty()) fail(spec, key, "expected at least one value");
    return p;
  }

 private:
  std::string file_;
};

std::string draw(const Parameter& p, SplitMix& rng) {
  const double u = rng.uniform();
  if (p.random == "uniform") return format_number(p.low + u * (p.high - p.low));
  if (p.random == "log_uniform") {
    return format_number(std::exp(std::log(p.low) + u * (std::log(p.high) - std::log(p.low))));
  }
  if (p.random == "integer") {
    const double span = p.high - p.low + 1;
    return format_number(p.low + std::min(span - 1, std::floor(u * span)));
  }
  const size_t n = p.choices.size();
  return p.choices[std::min(n - 1, static_cast<size_t>(u * static_cast<double>(n)))];
}

std::string hex(uint64_t x, int digits) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(x));
  return std::string(buf + 16 - digits);
}

}  // namespace

uint64_t fnv1a(const std::string& text) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string format_number(double x) {
  if (x == 0) return "0";  // also turns -0 into 0
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.12g", x);
  return buf;
}

std::vector<Override> Sweep::overrides(const Run& run) const {
  std::vector<Override> out = set;
  const Point& p = points[run.point];
  out.insert(out.end(), p.overrides.begin(), p.overrides.end());
  out.emplace_back(output, run.dir + "/out");
  return out;
}

const Run* Sweep::find_run(const std::string& id) const {
  for (const Run& r : expanded) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

Sweep load(const std::string& file, const std::string& results) {
  Sweep s;
  std::error_code ec;
  s.file = fs::absolute(file, ec).lexically_normal().string();
  s.name = fs::path(file).stem().string();
  Reader r(s.file);
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw ConfigError("cannot read the sweep file", "", {s.file, 0, 0});
  } catch (const YAML::Exception& e) {
    throw ConfigError("invalid YAML: " + e.msg, "", {s.file, e.mark.line + 1, e.mark.column + 1});
  }
  if (!root.IsMap()) r.fail(root, "", "expected a map (base, parameters, runs, results...)");

  static const std::vector<std::string> keys = {"base",    "set",      "parameters", "runs",
                                                "samples", "seed",     "seeds",      "results",
                                                "metric",  "fraction", "goal",       "output"};
  for (const auto& kv : root) {
    const std::string k = kv.first.Scalar();
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
      r.fail(kv.first, k,
             "unknown key '" + k + "' (expected one of " + text::join(keys, ", ") + ")",
             text::did_you_mean(k, keys));
    }
  }

  const fs::path dir = fs::path(s.file).parent_path();
  const YAML::Node base = root["base"];
  if (!base) r.fail(root, "base", "expected 'base': the configuration file(s) to vary");
  std::vector<YAML::Node> bases;
  if (base.IsSequence()) {
    for (const auto& b : base) bases.push_back(b);
  } else {
    bases.push_back(base);
  }
  for (const auto& b : bases) {
    const std::string f = r.string(b, "base");
    const fs::path p = fs::path(f).is_absolute() ? fs::path(f) : dir / f;
    if (!fs::is_regular_file(p, ec)) {
      r.fail(b, "base",
             "expected an existing configuration file, found '" + f + "' (looked for " +
                 p.lexically_normal().string() + ")");
    }
    s.base.push_back(p.lexically_normal().string());
  }

  if (const YAML::Node set = root["set"]) {
    if (!set.IsMap()) r.fail(set, "set", "expected a map of path: value, found " + r.kind(set));
    for (const auto& kv : set) s.set.emplace_back(kv.first.Scalar(), r.value(kv.second));
  }
  if (const YAML::Node ps = root["parameters"]) {
    if (!ps.IsMap()) {
      r.fail(ps, "parameters", "expected a map of path: values, found " + r.kind(ps));
    }
    for (const auto& kv : ps) s.parameters.push_back(r.parameter(kv.first.Scalar(), kv.second));
  }
  if (root["runs"]) s.runs = r.integer(root["runs"], "runs", 1);
  if (root["samples"]) s.samples = r.integer(root["samples"], "samples", 1);
  if (root["seed"]) s.seed = static_cast<uint64_t>(r.integer(root["seed"], "seed", 0));
  if (root["seeds"]) s.seeds = r.string(root["seeds"], "seeds", {"derived", "common"});
  if (root["metric"]) s.metric = r.string(root["metric"], "metric", {"final", "auc"});
  if (root["goal"]) s.goal = r.string(root["goal"], "goal", {"max", "min"});
  if (root["output"]) s.output = r.string(root["output"], "output");
  if (root["fraction"]) {
    s.fraction = r.number(root["fraction"], "fraction");
    if (s.fraction <= 0 || s.fraction > 1) {
      r.fail(root["fraction"], "fraction", "expected a fraction in (0, 1]");
    }
  }
  std::string res = results;
  if (res.empty()) {
    if (!root["results"]) r.fail(root, "results", "expected 'results': the results directory");
    res = r.string(root["results"], "results");
  }
  s.results = fs::absolute(res, ec).lexically_normal().string();
  while (s.results.size() > 1 && s.results.back() == '/') s.results.pop_back();

  bool random = false;
  for (const auto& p : s.parameters) random = random || !p.random.empty();
  if (random && s.samples == 0) {
    r.fail(root, "samples", "random parameters need 'samples': the number of joint draws");
  }
  if (!random && s.samples != 0) {
    r.fail(root["samples"], "samples", "'samples' is given but no parameter is drawn at random");
  }

  // Every path must name something an override can set: check against the base configuration
  // (without building it) so that a typo fails here, with a hint, and not in every run.
  {
    ConfigTree tree;
    for (const auto& b : s.base) tree.load_file(b);
    try {
      for (const auto& [path, value] : s.set) tree.override_value(path, value);
      for (const auto& p : s.parameters) {
        tree.override_value(
            p.path, p.values.empty() ? (p.choices.empty() ? "0" : p.choices[0]) : p.values[0]);
      }
    } catch (ConfigError& e) {
      throw ConfigError(e.message() + " (in the sweep file)", e.path(), {s.file, 0, 0}, e.hint());
    }
  }

  // Grid of the listed values (first parameter outermost), crossed with the joint random draws.
  std::vector<std::vector<Override>> grid(1);
  for (const auto& p : s.parameters) {
    if (!p.random.empty()) continue;
    std::vector<std::vector<Override>> next;
    for (const auto& g : grid) {
      for (const auto& v : p.values) {
        next.push_back(g);
        next.back().emplace_back(p.path, v);
      }
    }
    grid.swap(next);
  }
  std::vector<std::vector<Override>> draws(1);
  if (random) {
    draws.assign(static_cast<size_t>(s.samples), {});
    SplitMix rng{mix(s.seed ^ 0x5eedULL)};
    for (auto& d : draws) {
      for (const auto& p : s.parameters) {
        if (!p.random.empty()) d.emplace_back(p.path, draw(p, rng));
      }
    }
  }
  std::set<std::string> seen;
  for (const auto& g : grid) {
    for (const auto& d : draws) {
      Point pt;
      pt.index = s.points.size();
      // Keep the sweep file's parameter order.
      for (const auto& p : s.parameters) {
        for (const auto* src : {&g, &d}) {
          for (const auto& o : *src) {
            if (o.first == p.path) pt.overrides.push_back(o);
          }
        }
      }
      std::vector<Override> sorted = pt.overrides;
      std::sort(sorted.begin(), sorted.end());
      std::string canonical;
      for (const auto& [k, v] : sorted) canonical += k + "=" + v + "\n";
      pt.id = hex(fnv1a(canonical), 12);
      if (!seen.insert(pt.id).second) continue;  // a repeated draw or value: one point
      for (int64_t k = 0; k < s.runs; ++k) {
        Run run;
        run.index = s.expanded.size();
        run.point = s.points.size();
        run.replicate = k;
        run.id = pt.id + "-" + std::to_string(k);
        run.seed = s.seeds == "common"
                       ? s.seed + static_cast<uint64_t>(k)
                       : mix(fnv1a(canonical + "run=" + std::to_string(k)) ^ mix(s.seed)) &
                             ((1ULL << 48) - 1);
        run.dir = s.results + "/runs/" + pt.id + "/" + std::to_string(k);
        s.expanded.push_back(run);
      }
      s.points.push_back(std::move(pt));
    }
  }
  return s;
}

}  // namespace grl::sweep
