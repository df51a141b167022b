// Save files of the approximators (representations and sample projectors): a text header line
// "<magic> <object path> <signature>" that identifies the configuration, then raw little-endian
// 64-bit words. Loading refuses a file whose header differs (another configuration) and one that
// is truncated, with a ConfigError naming the file.
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "grl/core/configurable.h"
#include "grl/core/errors.h"
#include "grl/core/io.h"
#include "grl/core/text.h"
#include "grl/projectors/projection.h"

namespace grl::saved {

inline std::string header(const std::string& magic, const Configurable& owner,
                          const std::string& signature) {
  return magic + " " + owner.path() + " " + signature + "\n";
}

// The file name of a save/load message: file prefix + the object's suffix + ".dat".
inline std::string file_name(const Configurable& owner, const Configuration& message) {
  return message.get<std::string>("file") + owner.file_suffix() + ".dat";
}

class Writer {
 public:
  Writer(const std::string& magic, const Configurable& owner, const std::string& signature)
      : data_(header(magic, owner, signature)) {}

  void u64(uint64_t v) { raw(&v, sizeof(v)); }
  void f64(double v) { raw(&v, sizeof(v)); }
  void vector(const Vector& v) {
    u64(static_cast<uint64_t>(v.size()));
    for (Eigen::Index i = 0; i < v.size(); ++i) f64(v[i]);
  }
  void doubles(const std::vector<double>& v) {
    u64(v.size());
    for (double x : v) f64(x);
  }
  void projection(const Projection& p) {
    u64(p.kind == Projection::Kind::kDense ? 1 : 0);
    u64(p.indices.size());
    for (int64_t i : p.indices) u64(static_cast<uint64_t>(i));
    doubles(p.weights);
    vector(p.dense);
    vector(p.query);
  }
  void save(const std::string& file) const { write_file_atomically(file, data_); }

 private:
  void raw(const void* p, size_t n) { data_.append(static_cast<const char*>(p), n); }
  std::string data_;
};

class Reader {
 public:
  Reader(const std::string& file, const std::string& magic, const Configurable& owner,
         const std::string& signature)
      : file_(file), path_(owner.path()) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw ConfigError("cannot open saved state '" + file + "'", path_);
    data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    const std::string expected = header(magic, owner, signature);
    const size_t end = data_.find('\n');
    const std::string found = end == std::string::npos ? data_ : data_.substr(0, end + 1);
    if (found != expected) {
      throw ConfigError("saved state '" + file + "' is from another configuration (expected header '" +
                            text::trim(expected) + "', found '" + text::trim(found.substr(0, 200)) + "')",
                        path_);
    }
    pos_ = end + 1;
  }

  uint64_t u64() {
    uint64_t v;
    raw(&v, sizeof(v));
    return v;
  }
  double f64() {
    double v;
    raw(&v, sizeof(v));
    return v;
  }
  // A count of items of at least `item_bytes` each; refuses counts the file cannot hold.
  size_t count(size_t item_bytes = 8) {
    const uint64_t n = u64();
    if (item_bytes > 0 && n > (data_.size() - pos_) / item_bytes) corrupt();
    return static_cast<size_t>(n);
  }
  Vector vector() {
    const size_t n = count();
    Vector v(static_cast<Eigen::Index>(n));
    for (size_t i = 0; i < n; ++i) v[static_cast<Eigen::Index>(i)] = f64();
    return v;
  }
  // A vector that must have `n` elements.
  Vector vector(size_t n) {
    Vector v = vector();
    if (static_cast<size_t>(v.size()) != n) corrupt();
    return v;
  }
  std::vector<double> doubles() {
    const size_t n = count();
    std::vector<double> v(n);
    for (double& x : v) x = f64();
    return v;
  }
  Projection projection() {
    Projection p;
    p.kind = u64() == 1 ? Projection::Kind::kDense : Projection::Kind::kIndex;
    p.indices.resize(count());
    for (int64_t& i : p.indices) i = static_cast<int64_t>(u64());
    p.weights = doubles();
    p.dense = vector();
    p.query = vector();
    return p;
  }
  // Every byte consumed.
  void finish() const {
    if (pos_ != data_.size()) corrupt();
  }
  [[noreturn]] void corrupt() const {
    throw ConfigError("saved state '" + file_ + "' is truncated or corrupt", path_);
  }

 private:
  void raw(void* p, size_t n) {
    if (data_.size() - pos_ < n) corrupt();
    std::memcpy(p, data_.data() + pos_, n);
    pos_ += n;
  }
  std::string file_, path_, data_;
  size_t pos_ = 0;
};

}  // namespace grl::saved
