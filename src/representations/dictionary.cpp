// representation/dictionary: stores examples as key-value pairs. The key is the projection itself
// (its kind, indices, weights and dense values, compared exactly), so with a discrete projector
// such as projector/grid/index it is a table that only holds the entries that were written.
// Reading an unknown key gives zeros. write moves the stored value alpha of the way to the target
// (an unknown key starts at 0, so alpha = 1 stores the target); update adds delta.
#include <algorithm>
#include <cstring>
#include <unordered_map>

#include "grl/representations/representation.h"
#include "saved_state.h"

namespace grl {
namespace {

constexpr char kMagic[] = "GRL-DICTIONARY-1";

class DictionaryRepresentation : public Representation {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("outputs", "Number of outputs", 1).range(1, 1000000));
  }

  void configure(Configuration& config) override {
    outputs_ = config.get<size_t>("outputs");
    zero_.setZero(static_cast<Eigen::Index>(outputs_));
    table_.clear();
  }

  void reconfigure(const Configuration& config) override {
    const std::string action = config.get<std::string>("action", "");
    if (action == "reset") {
      table_.clear();
    } else if (action == "save") {
      save(saved::file_name(*this, config));
    } else if (action == "load") {
      load(saved::file_name(*this, config));
    }
  }

  size_t outputs() const override { return outputs_; }
  size_t entries() const { return table_.size(); }

  double value(const Projection& p) const override { return find(p)[0]; }

  void read(const Projection& p, Vector* result) const override {
    const Vector& v = find(p);
    if (result->size() != v.size()) result->resize(v.size());
    *result = v;
  }

  void update(const Projection& p, double delta) override { entry(p)[0] += delta; }

  void update(const Projection& p, const Vector& delta) override {
    Vector& v = entry(p);
    const Eigen::Index n = std::min(v.size(), delta.size());
    v.head(n) += delta.head(n);
  }

  void write(const Projection& p, const Vector& target, double alpha) override {
    if (static_cast<size_t>(target.size()) != outputs_) {
      throw ConfigError("target has " + std::to_string(target.size()) + " elements, expected " +
                            std::to_string(outputs_) + " outputs",
                        path());
    }
    Vector& v = entry(p);
    v += alpha * (target - v);
  }

 private:
  // The projection as bytes (reusing the key buffer).
  const std::string& key(const Projection& p) const {
    const bool dense = p.kind == Projection::Kind::kDense;
    const size_t words = 2 + (dense ? static_cast<size_t>(p.dense.size()) : p.indices.size() + p.weights.size());
    key_.resize(words * 8);
    char* at = key_.data();
    auto put = [&](const void* src, size_t n) {
      if (n == 0) return;  // an empty projection's data() may be null
      std::memcpy(at, src, n);
      at += n;
    };
    const uint64_t kind = dense ? 1 : 0, count = dense ? static_cast<uint64_t>(p.dense.size()) : p.indices.size();
    put(&kind, 8);
    put(&count, 8);
    if (dense) {
      put(p.dense.data(), static_cast<size_t>(p.dense.size()) * 8);
    } else {
      put(p.indices.data(), p.indices.size() * 8);
      put(p.weights.data(), p.weights.size() * 8);
    }
    return key_;
  }

  const Vector& find(const Projection& p) const {
    auto it = table_.find(key(p));
    return it == table_.end() ? zero_ : it->second;
  }

  Vector& entry(const Projection& p) {
    auto it = table_.find(key(p));
    if (it != table_.end()) return it->second;
    return table_.emplace(key_, zero_).first->second;
  }

  std::string signature() const { return std::to_string(outputs_); }

  void save(const std::string& file) const {
    saved::Writer out(kMagic, *this, signature());
    out.u64(table_.size());
    for (const auto& [k, v] : table_) {
      out.u64(k.size());
      for (size_t i = 0; i < k.size(); i += 8) {
        uint64_t word;
        std::memcpy(&word, k.data() + i, 8);
        out.u64(word);
      }
      out.vector(v);
    }
    out.save(file);
  }

  void load(const std::string& file) {
    saved::Reader in(file, kMagic, *this, signature());
    std::unordered_map<std::string, Vector> table;
    const size_t n = in.count(24);
    for (size_t e = 0; e < n; ++e) {
      const size_t bytes = in.count(1);
      if (bytes % 8 != 0) in.corrupt();
      std::string k(bytes, '\0');
      for (size_t i = 0; i < bytes; i += 8) {
        const uint64_t word = in.u64();
        std::memcpy(k.data() + i, &word, 8);
      }
      table[k] = in.vector(outputs_);
    }
    in.finish();
    table_ = std::move(table);
  }

  size_t outputs_ = 1;
  Vector zero_;
  std::unordered_map<std::string, Vector> table_;
  mutable std::string key_;
};

GRL_REGISTER_TYPE(DictionaryRepresentation, "representation/dictionary",
                  "Stores examples as key-value pairs in a dictionary");

}  // namespace
}  // namespace grl
