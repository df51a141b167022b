// The sample store shared by projector/sample/ann and projector/sample/ertree: a ring of at most
// `samples` (input, output) pairs (the oldest is replaced once it is full), cleared on reset and
// written to / read from a save file.
#pragma once

#include <string>
#include <vector>

#include "../representations/saved_state.h"
#include "grl/core/text.h"
#include "grl/projectors/sample.h"

namespace grl {

class SampleStoreProjector : public SampleProjector {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("samples", "Maximum number of samples to store", 1000).range(1, 100000000));
    std::string dims = "int.observation_dims";
    if (text::starts_with(role, "pair")) dims = "int.observation_dims+int.action_dims";
    if (text::starts_with(role, "action")) dims = "int.action_dims";
    config->push_back(CRP::Int("inputs", dims, "Number of input dimensions", 0).range(0, 100000).system());
  }

  void configure(Configuration& config) override {
    capacity_ = config.get<size_t>("samples");
    inputs_ = config.get<size_t>("inputs");
    if (inputs_ == 0) throw ConfigError("'inputs' is 0; give the number of input dimensions", path());
    clear();
  }

  void reconfigure(const Configuration& config) override {
    const std::string action = config.get<std::string>("action", "");
    if (action == "reset") {
      clear();
      rebuild();
    } else if (action == "save") {
      save(saved::file_name(*this, config));
    } else if (action == "load") {
      load(saved::file_name(*this, config));
    }
  }

  size_t inputs() const override { return inputs_; }
  size_t outputs() const override { return outputs_; }
  size_t samples() const override { return count_; }
  size_t memory() const override { return capacity_; }
  const Vector& sample_input(size_t i) const override { return in_[i]; }
  const Vector& sample_output(size_t i) const override { return out_[i]; }
  Vector& sample_output(size_t i) override { return out_[i]; }

  void push(const Vector& input, const Vector& output) override {
    if (static_cast<size_t>(input.size()) != inputs_) {
      throw ConfigError("sample input has " + std::to_string(input.size()) + " dimensions, expected " +
                            std::to_string(inputs_),
                        path());
    }
    if (outputs_ == 0) outputs_ = static_cast<size_t>(output.size());
    if (static_cast<size_t>(output.size()) != outputs_) {
      throw ConfigError("sample output has " + std::to_string(output.size()) + " dimensions, expected " +
                            std::to_string(outputs_),
                        path());
    }
    const size_t slot = next_;
    if (slot == in_.size()) {
      in_.push_back(input);
      out_.push_back(output);
    } else {
      in_[slot] = input;
      out_[slot] = output;
    }
    next_ = next_ + 1 == capacity_ ? 0 : next_ + 1;
    if (count_ < capacity_) ++count_;
    stored(slot);
  }

 protected:
  // A sample was written into `slot` (new, or replacing an older one).
  virtual void stored(size_t slot) = 0;
  // The store changed wholesale (reset, load): rebuild the search structure.
  virtual void rebuild() = 0;
  // Extra words identifying the configuration in save files.
  virtual std::string signature() const {
    return std::to_string(capacity_) + " " + std::to_string(inputs_);
  }

  void clear() {
    in_.clear();
    out_.clear();
    count_ = next_ = 0;
    outputs_ = fixed_outputs_;
  }

  void save(const std::string& file) const {
    saved::Writer w("GRL-SAMPLES-1", *this, signature());
    w.u64(count_);
    w.u64(next_);
    w.u64(outputs_);
    for (size_t i = 0; i < count_; ++i) {
      w.vector(in_[i]);
      w.vector(out_[i]);
    }
    w.save(file);
  }

  void load(const std::string& file) {
    saved::Reader r(file, "GRL-SAMPLES-1", *this, signature());
    const size_t count = r.count(16), next = r.u64(), outputs = r.u64();
    if (count > capacity_ || next >= capacity_ || (fixed_outputs_ && outputs != fixed_outputs_)) r.corrupt();
    std::vector<Vector> in(count), out(count);
    for (size_t i = 0; i < count; ++i) {
      in[i] = r.vector(inputs_);
      out[i] = r.vector(outputs);
    }
    r.finish();
    in_ = std::move(in);
    out_ = std::move(out);
    count_ = count;
    next_ = next;
    outputs_ = outputs;
    rebuild();
  }

  size_t capacity_ = 1000, inputs_ = 0, outputs_ = 0, fixed_outputs_ = 0;
  size_t count_ = 0, next_ = 0;
  std::vector<Vector> in_, out_;
};

}  // namespace grl
