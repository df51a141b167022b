// representation/parameterized/linear (algorithm facts B.2): linear in its parameters.
//
// Memory grows with the features actually touched: parameters live in a dense array when the
// memory is small and in a sparse hash table otherwise. Either way an untouched parameter k has
// the value U(init_min, init_max) drawn from hash(run key, k), so initial weights are random,
// reproducible, and independent of the order in which features are first touched.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "grl/core/io.h"
#include "grl/core/sparse_map.h"
#include "grl/core/text.h"
#include "grl/representations/representation.h"
#include "grl/traces/trace.h"

namespace grl {
namespace {

constexpr size_t kDenseLimit = size_t(1) << 20;  // parameters; 8 MB
constexpr char kMagic[] = "GRL-LINEAR-1";
static_assert(TraceEntry::kSinks == SparseMap<double>::kSinks, "a trace entry's sinks are the table's");

class LinearRepresentation : public ParameterizedRepresentation {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("init_min", "Lower initial value limit", Vector::Zero(1)));
    config->push_back(CRP::Vec("init_max", "Upper initial value limit", Vector::Ones(1)));
    config->push_back(CRP::Int("memory", "int.memory", "Feature vector size", 8388608).range(1, static_cast<double>(INT64_MAX)).system());
    config->push_back(CRP::Int("outputs", "Number of outputs", 1).range(1, 100000));
    config->push_back(CRP::Vec("output_min", "Lower output limit", Vector()));
    config->push_back(CRP::Vec("output_max", "Upper output limit", Vector()));
    config->push_back(CRP::Int("limit", "Clamp parameters to the output range", 0).range(0, 1));
  }

  void configure(Configuration& config) override {
    memory_ = config.get<size_t>("memory");
    outputs_ = config.get<size_t>("outputs");
    init_min_ = per_output(config.get<Vector>("init_min"), "init_min", 0);
    init_max_ = per_output(config.get<Vector>("init_max"), "init_max", 1);
    output_min_ = per_output(config.get<Vector>("output_min"), "output_min", -kInf);
    output_max_ = per_output(config.get<Vector>("output_max"), "output_max", kInf);
    limit_ = config.get<bool>("limit");
    if (memory_ > INT64_MAX / outputs_) throw ConfigError("memory * outputs is too large", path());
    dense_mode_ = memory_ * outputs_ <= kDenseLimit;
    clamped_ = (output_min_.array() > -kInf).any() || (output_max_.array() < kInf).any();
    reinitialize();
  }

  void reconfigure(const Configuration& config) override {
    const std::string action = config.get<std::string>("action", "");
    if (action == "reset") {
      reinitialize();
    } else if (action == "save") {
      save(config.get<std::string>("file") + file_suffix() + ".dat");
    } else if (action == "load") {
      load(config.get<std::string>("file") + file_suffix() + ".dat");
    }
  }

  size_t outputs() const override { return outputs_; }
  size_t size() const override { return memory_ * outputs_; }
  uint64_t version() const override { return version_; }

  double value(const Projection& p) const override {
    if (outputs_ == 1 && p.binary() && !clamped_ && !p.indices.empty()) return binary_sum(p) / static_cast<double>(p.indices.size());
    return clamp(raw(p, 0), 0);
  }

  // Binary projections of one size, read from the sparse table in one pass (two to four of
  // them: the actions of a Q policy); sums and divisions as value() does them.
  void values(const Projection* ps, size_t n, double* out) const override {
    const size_t m = n > 0 ? ps[0].indices.size() : 0;
    bool batch = n >= 2 && n <= 4 && m > 0 && outputs_ == 1 && !clamped_ && !dense_mode_;
    for (size_t k = 0; batch && k < n; ++k) batch = ps[k].binary() && ps[k].indices.size() == m;
    if (!batch) return Representation::values(ps, n, out);
    const int64_t* keys[4];
    for (size_t k = 0; k < n; ++k) keys[k] = ps[k].indices.data();
    double sums[4];
    int64_t bad = Projection::kInvalid;
    auto init = [this](int64_t k) { return initial(static_cast<size_t>(k)); };
    switch (n) {
      case 2: sparse_.sums<2>(keys, m, init, memory_, &bad, sums); break;
      case 3: sparse_.sums<3>(keys, m, init, memory_, &bad, sums); break;
      default: sparse_.sums<4>(keys, m, init, memory_, &bad, sums); break;
    }
    if (bad != Projection::kInvalid) [[unlikely]] index_error(bad);
    for (size_t k = 0; k < n; ++k) out[k] = sums[k] / static_cast<double>(m);
  }

  void read(const Projection& p, Vector* result) const override {
    if (static_cast<size_t>(result->size()) != outputs_) result->resize(static_cast<Eigen::Index>(outputs_));
    for (size_t o = 0; o < outputs_; ++o) (*result)[static_cast<Eigen::Index>(o)] = clamp(raw(p, o), o);
  }

  void update(const Projection& p, double delta) override {
    ++version_;
    update_output(p, 0, delta);
  }

  // Every trace entry moves by delta * weight, as in Representation::update. A sparse table
  // remembers in each binary entry where its parameters are, so that the entry's later updates
  // (an entry stays in the trace for several steps) need no lookups.
  void update(const Trace& trace, double delta) override {
    ++version_;
    if (limit_ || outputs_ != 1 || dense_mode_ || sparse_.position_end() > UINT32_MAX) {
      Representation::update(trace, delta);
      return;
    }
    const Trace::Runs runs = trace.runs();
    update_entries(runs.first, runs.first_size, delta);
    update_entries(runs.second, runs.second_size, delta);
  }

  // One pass over the parameters of a binary projection: their positions are found (absent
  // ones inserted with their initial values, as the update would), summed in the order value()
  // sums them, and moved. The positions are remembered, so that the trace entry of this
  // projection (SARSA adds it to the trace next) needs no lookups at its first update.
  double update_toward(const Projection& p, double target, double alpha) override {
    ++version_;
    if (limit_ || clamped_ || outputs_ != 1 || dense_mode_ || !p.binary() || p.indices.empty() ||
        sparse_.position_end() > UINT32_MAX)
      return Representation::update_toward(p, target, alpha);
    const size_t n = p.indices.size();
    Located& rec = located_[located_next_];
    located_next_ ^= 1;
    rec.indices = p.indices;
    const double sum = find_cells(p, &rec.cells);  // checks the indices before any change
    rec.epoch = sparse_.epoch();
    const double delta = target - sum / static_cast<double>(n);
    const double step = alpha * delta;
    if (!std::isfinite(step)) non_finite(step);
    sparse_.add_at(rec.cells.data(), n, step);  // removed indices' positions are sinks
    return delta;
  }

  void update(const Projection& p, const Vector& delta) override {
    ++version_;
    for (size_t o = 0; o < outputs_ && o < static_cast<size_t>(delta.size()); ++o)
      update_output(p, o, delta[static_cast<Eigen::Index>(o)]);
  }

  Vector params() const override {
    Vector v(static_cast<Eigen::Index>(size()));
    for (size_t k = 0; k < size(); ++k) v[static_cast<Eigen::Index>(k)] = get(k);
    return v;
  }

  void set_params(const Vector& params) override {
    if (static_cast<size_t>(params.size()) != size()) {
      throw ConfigError("set_params: expected " + std::to_string(size()) + " parameters, got " +
                            std::to_string(params.size()),
                        path());
    }
    ++version_;
    for (size_t k = 0; k < size(); ++k) ref(k) = params[static_cast<Eigen::Index>(k)];
  }

  // Number of parameters that have been written (for memory reports and tests).
  size_t touched() const { return dense_mode_ ? size() : sparse_.size(); }

 private:
  Vector per_output(const Vector& v, const char* name, double fill) const {
    if (v.size() == 0) return Vector::Constant(static_cast<Eigen::Index>(outputs_), fill);
    if (v.size() == 1) return Vector::Constant(static_cast<Eigen::Index>(outputs_), v[0]);
    if (static_cast<size_t>(v.size()) != outputs_) {
      throw ConfigError(std::string("'") + name + "' should have 1 or " + std::to_string(outputs_) +
                            " elements, found " + text::format_vector(v),
                        path());
    }
    return v;
  }

  void reinitialize() {
    ++version_;
    key_ = rng().next();
    sparse_.clear();
    if (dense_mode_) {
      dense_.resize(size());
      for (size_t k = 0; k < dense_.size(); ++k) dense_[k] = initial(k);
    } else {
      dense_.clear();
      dense_.shrink_to_fit();
    }
  }

  double initial(size_t k) const {
    const size_t o = outputs_ == 1 ? 0 : k % outputs_;
    const double lo = init_min_[static_cast<Eigen::Index>(o)], hi = init_max_[static_cast<Eigen::Index>(o)];
    return lo + (hi - lo) * hash_uniform(key_, k);
  }

  double get(size_t k) const {
    if (dense_mode_) return dense_[k];
    const double* v = sparse_.find(static_cast<int64_t>(k));
    return v ? *v : initial(k);
  }

  double& ref(size_t k) {
    if (dense_mode_) return dense_[k];
    return sparse_.insert_with(static_cast<int64_t>(k), [&] { return initial(k); });
  }

  void check_index(int64_t i) const {
    if (static_cast<uint64_t>(i) >= memory_ && i != Projection::kInvalid) [[unlikely]] index_error(i);
  }

  [[noreturn, gnu::noinline, gnu::cold]] void index_error(int64_t i) const {
    throw ConfigError("feature index " + std::to_string(i) + " is outside the memory (" +
                          std::to_string(memory_) + "); make 'memory' match the projector",
                      path());
  }

  // Sum of the parameters at the valid indices of a binary projection (one output).
  double binary_sum(const Projection& p) const {
    if (p.indices.empty()) return 0;
    if (dense_mode_) {
      for (int64_t i : p.indices) check_index(i);
      double s = 0;
      for (int64_t i : p.indices)
        if (i != Projection::kInvalid) s += dense_[static_cast<size_t>(i)];
      return s;
    }
    // The range check is part of the lookup pass.
    int64_t bad = Projection::kInvalid;
    const double s = sparse_.sum(p.indices.data(), p.indices.size(),
                                 [this](int64_t k) { return initial(static_cast<size_t>(k)); }, memory_, &bad);
    if (bad != Projection::kInvalid) [[unlikely]] index_error(bad);
    return s;
  }

  double raw(const Projection& p, size_t o) const {
    if (p.kind == Projection::Kind::kDense) {
      if (static_cast<size_t>(p.dense.size()) > memory_) check_index(p.dense.size() - 1);
      double s = 0;
      for (Eigen::Index k = 0; k < p.dense.size(); ++k)
        s += get(static_cast<size_t>(k) * outputs_ + o) * p.dense[k];
      return s;
    }
    const size_t n = p.indices.size();
    if (n == 0) return 0;
    double s = 0;
    if (p.weights.empty()) {
      for (size_t j = 0; j < n; ++j) {
        const int64_t i = p.indices[j];
        if (i == Projection::kInvalid) continue;
        check_index(i);
        s += get(static_cast<size_t>(i) * outputs_ + o);
      }
      return s / static_cast<double>(n);
    }
    for (size_t j = 0; j < n; ++j) {
      const int64_t i = p.indices[j];
      if (i == Projection::kInvalid) continue;
      check_index(i);
      s += get(static_cast<size_t>(i) * outputs_ + o) * p.weights[j];
    }
    return s;
  }

  [[noreturn, gnu::noinline, gnu::cold]] void non_finite(double delta) const {
    throw NumericError(path(), "update with a non-finite value (" + text::format_double(delta) +
                                   "); the learning diverged");
  }

  // The table positions of p's indices, one per index (a sink for removed ones), inserting initial
  // values for new ones as an update would; a bad index throws before anything changes.
  // Returns the sum of the values at the valid indices, in index order (as value() sums them).
  // Inlined: it is update_toward()'s hot loop.
  [[gnu::always_inline]] double find_cells(const Projection& p, std::vector<uint32_t>* cells) {
    const size_t n = p.indices.size();
    const int64_t* indices = p.indices.data();
    // Every index valid and inside a power-of-two memory: one check for all, one pass.
    if (SparseMap<double>::all_below_power_of_two(indices, n, memory_)) {
      sparse_.reserve(n);
      cells->resize(n);
      return sparse_.locate_all(indices, n, cells->data(), [this](int64_t k) { return initial(static_cast<size_t>(k)); });
    }
    for (int64_t i : p.indices) check_index(i);
    sparse_.reserve(n);
    cells->resize(n);
    uint32_t* out = cells->data();
    double sum = 0;
    for (size_t j = 0; j < n; ++j) {
      const int64_t k = indices[j];
      if (k == Projection::kInvalid) {
        out[j] = static_cast<uint32_t>(sparse_.sink(j % SparseMap<double>::kSinks));
        continue;
      }
      out[j] = static_cast<uint32_t>(sparse_.locate(k, [&] { return initial(static_cast<size_t>(k)); }));
      sum += sparse_.value_at(out[j]);
    }
    return sum;
  }

  // update(trace, delta) for a run of n entries.
  void update_entries(const TraceEntry* entries, size_t n, double delta) {
    for (size_t i = 0; i < n; ++i) {
      const TraceEntry& e = entries[i];
      const Projection& p = e.projection;
      const double d = delta * e.weight;
      if (!p.binary()) {
        update_output(p, 0, d);
        continue;
      }
      if (!std::isfinite(d)) non_finite(d);
      if (e.cells_owner != this || e.cells_epoch != sparse_.epoch() || e.cells.size() != p.indices.size())
        locate(e);
      // A replacing trace removes indices from older entries (47% of the positions an update
      // visits, in sarsa_tc.yaml) and points their positions at sinks (TraceEntry::removed), so
      // every entry is one loop of the same length without a branch per index.
      if (e.valid == 0) continue;
      sparse_.add_at(e.cells.data(), e.cells.size(), d);
    }
  }

  // Fills the entry's cells with the table positions of its indices: those update_toward()
  // found for the same projection if the table has not been rebuilt since, found anew otherwise.
  void locate(const TraceEntry& e) {
    const Projection& p = e.projection;
    const Located* found = nullptr;
    for (const Located& rec : located_) {
      if (rec.epoch == sparse_.epoch() && rec.indices == p.indices) {
        found = &rec;
        break;
      }
    }
    if (found != nullptr)
      e.cells = found->cells;
    else
      find_cells(p, &e.cells);
    e.cells_owner = this;
    e.cells_epoch = sparse_.epoch();
    e.cells_sink = static_cast<uint32_t>(sparse_.sink());
    e.cells_sink_step = static_cast<uint32_t>(sparse_.sink_step());
  }

  void update_output(const Projection& p, size_t o, double delta) {
    if (!std::isfinite(delta)) non_finite(delta);
    if (p.kind == Projection::Kind::kDense) {
      const double scale = delta / std::max(p.dense.squaredNorm(), 0.001);
      for (Eigen::Index k = 0; k < p.dense.size(); ++k)
        if (p.dense[k] != 0) adjust(static_cast<size_t>(k) * outputs_ + o, p.dense[k] * scale);
      return;
    }
    if (p.weights.empty()) {
      if (!limit_ && outputs_ == 1) {  // the common case: binary features, one output
        // Checked before the first change, so that a bad index changes nothing.
        for (int64_t i : p.indices) check_index(i);
        if (dense_mode_) {
          double* w = dense_.data();
          for (int64_t i : p.indices)
            if (i != Projection::kInvalid) w[i] += delta;
        } else {
          sparse_.add(p.indices.data(), p.indices.size(), delta,
                      [this](int64_t k) { return initial(static_cast<size_t>(k)); });
        }
        return;
      }
      for (int64_t i : p.indices) {
        if (i == Projection::kInvalid) continue;
        check_index(i);
        adjust(static_cast<size_t>(i) * outputs_ + o, delta);
      }
      return;
    }
    const double scale = delta / std::max(p.squared_norm(), 0.001);
    for (size_t j = 0; j < p.indices.size(); ++j) {
      const int64_t i = p.indices[j];
      if (i == Projection::kInvalid) continue;
      check_index(i);
      adjust(static_cast<size_t>(i) * outputs_ + o, p.weights[j] * scale);
    }
  }

  void adjust(size_t k, double delta) {
    double& w = ref(k);
    w += delta;
    if (limit_) {
      const size_t o = k % outputs_;
      w = std::clamp(w, output_min_[static_cast<Eigen::Index>(o)], output_max_[static_cast<Eigen::Index>(o)]);
    }
  }

  double clamp(double v, size_t o) const {
    if (!clamped_) return v;
    return std::clamp(v, output_min_[static_cast<Eigen::Index>(o)], output_max_[static_cast<Eigen::Index>(o)]);
  }

  // Save file: a text header identifying the configuration, then the key and the touched
  // parameters as (index, value) pairs of raw little-endian 64-bit words.
  std::string header() const {
    std::ostringstream os;
    os << kMagic << ' ' << path() << ' ' << memory_ << ' ' << outputs_ << ' '
       << text::format_vector(init_min_) << ' ' << text::format_vector(init_max_) << '\n';
    return os.str();
  }

  void save(const std::string& file) const {
    std::string data = header();
    std::vector<std::pair<int64_t, double>> items;
    if (dense_mode_) {
      for (size_t k = 0; k < dense_.size(); ++k) items.emplace_back(static_cast<int64_t>(k), dense_[k]);
    } else {
      sparse_.for_each([&](int64_t k, double v) { items.emplace_back(k, v); });
      std::sort(items.begin(), items.end());
    }
    auto put = [&](const void* p, size_t n) { data.append(static_cast<const char*>(p), n); };
    const uint64_t count = items.size();
    put(&key_, sizeof(key_));
    put(&count, sizeof(count));
    for (const auto& [k, v] : items) {
      put(&k, sizeof(k));
      put(&v, sizeof(v));
    }
    write_file_atomically(file, data);
  }

  void load(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw ConfigError("cannot open saved parameters '" + file + "'", path());
    std::string line;
    std::getline(in, line);
    if (line + "\n" != header()) {
      throw ConfigError("saved parameters '" + file + "' are from another configuration (expected header '" +
                            text::trim(header()) + "', found '" + line.substr(0, 200) + "')",
                        path());
    }
    uint64_t key = 0, count = 0;
    in.read(reinterpret_cast<char*>(&key), sizeof(key));
    in.read(reinterpret_cast<char*>(&count), sizeof(count));
    if (!in || count > size()) throw ConfigError("saved parameters '" + file + "' are truncated", path());
    std::vector<std::pair<int64_t, double>> items(count);
    for (auto& item : items) {
      in.read(reinterpret_cast<char*>(&item.first), sizeof(item.first));
      in.read(reinterpret_cast<char*>(&item.second), sizeof(item.second));
      if (!in || item.first < 0 || static_cast<size_t>(item.first) >= size() ||
          !std::isfinite(item.second))
        throw ConfigError("saved parameters '" + file + "' are truncated or corrupt", path());
    }
    ++version_;
    key_ = key;
    sparse_.clear();
    if (dense_mode_) {
      for (size_t k = 0; k < dense_.size(); ++k) dense_[k] = initial(k);
    }
    for (const auto& [k, v] : items) ref(static_cast<size_t>(k)) = v;
  }

  size_t memory_ = 1, outputs_ = 1;
  Vector init_min_, init_max_, output_min_, output_max_;
  bool limit_ = false, dense_mode_ = true, clamped_ = false;
  uint64_t key_ = 0;
  uint64_t version_ = 1;  // see Representation::version()
  std::vector<double> dense_;
  SparseMap<double> sparse_;
  // The positions found by the last two update_toward() calls (epoch 0: none; tables start at
  // epoch 1).
  struct Located {
    std::vector<int64_t> indices;
    std::vector<uint32_t> cells;
    uint64_t epoch = 0;
  };
  std::array<Located, 2> located_;
  size_t located_next_ = 0;
};

GRL_REGISTER_TYPE(LinearRepresentation, "representation/parameterized/linear",
                  "Linear-in-parameters representation", "representation/linear");

}  // namespace
}  // namespace grl
