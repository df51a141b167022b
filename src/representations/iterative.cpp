// representation/iterative: trains a downstream representation for several epochs on a batch.
//
// write(p, target, alpha) stores the example; finalize() writes every stored example into the
// downstream representation `epochs` times, finalizing it after every epoch (so a batch learner
// such as representation/parameterized/ann makes one batch step per epoch). With cumulative = 0
// the batch is cleared after training, so each finalize() trains on the examples written since
// the last one; with cumulative = 1 examples are kept and the training set grows. Reads and
// update() go straight to the downstream representation. The stored examples are saved, loaded
// and cleared on reset; the downstream representation handles its own state.
#include "grl/representations/representation.h"
#include "saved_state.h"

namespace grl {
namespace {

constexpr char kMagic[] = "GRL-ITERATIVE-1";

class IterativeRepresentation : public Representation {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("epochs", "Learning epochs", 1).range(1, 100000000));
    config->push_back(CRP::Int("cumulative", "Add to training set instead of replacing it", 0).range(0, 1));
    const std::string type = role.empty() ? "representation" : "representation." + role;
    config->push_back(CRP::Obj("representation", type, "Downstream representation"));
  }

  void configure(Configuration& config) override {
    epochs_ = config.get<size_t>("epochs");
    cumulative_ = config.get<bool>("cumulative");
    downstream_ = &config.require<Representation>("representation");
    batch_.clear();
    used_ = 0;
  }

  void reconfigure(const Configuration& config) override {
    const std::string action = config.get<std::string>("action", "");
    if (action == "reset") {
      used_ = 0;
    } else if (action == "save") {
      save(saved::file_name(*this, config));
    } else if (action == "load") {
      load(saved::file_name(*this, config));
    }
  }

  size_t outputs() const override { return downstream_->outputs(); }
  size_t examples() const { return used_; }
  double value(const Projection& p) const override { return downstream_->value(p); }
  void read(const Projection& p, Vector* result) const override { downstream_->read(p, result); }
  void update(const Projection& p, double delta) override { downstream_->update(p, delta); }
  void update(const Projection& p, const Vector& delta) override { downstream_->update(p, delta); }

  void write(const Projection& p, const Vector& target, double alpha) override {
    // Slots are reused after a non-cumulative finalize, so their buffers keep their capacity.
    if (used_ == batch_.size()) batch_.emplace_back();
    Example& e = batch_[used_++];
    e.projection.kind = p.kind;
    e.projection.indices.assign(p.indices.begin(), p.indices.end());
    e.projection.weights.assign(p.weights.begin(), p.weights.end());
    e.projection.dense = p.dense;
    e.projection.query = p.query;
    e.target = target;
    e.alpha = alpha;
  }

  void finalize() override {
    if (used_ == 0) return;
    for (size_t epoch = 0; epoch < epochs_; ++epoch) {
      for (size_t i = 0; i < used_; ++i) downstream_->write(batch_[i].projection, batch_[i].target, batch_[i].alpha);
      downstream_->finalize();
    }
    if (!cumulative_) used_ = 0;
  }

 private:
  struct Example {
    Projection projection;
    Vector target;
    double alpha = 1;
  };

  void save(const std::string& file) const {
    saved::Writer out(kMagic, *this, std::to_string(outputs()));
    out.u64(used_);
    for (size_t i = 0; i < used_; ++i) {
      out.projection(batch_[i].projection);
      out.vector(batch_[i].target);
      out.f64(batch_[i].alpha);
    }
    out.save(file);
  }

  void load(const std::string& file) {
    saved::Reader in(file, kMagic, *this, std::to_string(outputs()));
    const size_t n = in.count(48);
    std::vector<Example> batch(n);
    for (Example& e : batch) {
      e.projection = in.projection();
      e.target = in.vector(outputs());
      e.alpha = in.f64();
    }
    in.finish();
    batch_ = std::move(batch);
    used_ = n;
  }

  size_t epochs_ = 1, used_ = 0;
  bool cumulative_ = false;
  Representation* downstream_ = nullptr;
  std::vector<Example> batch_;
};

GRL_REGISTER_TYPE(IterativeRepresentation, "representation/iterative",
                  "Representation that iteratively trains a sub-representation");

}  // namespace
}  // namespace grl
