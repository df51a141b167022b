// representation/additive: the sum of two representations read through the same projection.
//
// `learning` chooses which of them learns: 1 or 2 only that one, 0 both. Learning moves the sum:
// write(p, target, alpha) and update(p, delta) give the learning representation the residual
// (target minus the other's output), and with both learning each takes half of the correction,
// so one write with alpha = 1 moves the sum to the target in every case (writing the full target
// into both would double-count the correction).
// Each sub-representation saves, loads and resets itself.
#include "grl/representations/representation.h"

namespace grl {
namespace {

class AdditiveRepresentation : public Representation {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    const std::string type = role.empty() ? "representation" : "representation." + role;
    config->push_back(CRP::Obj("representation1", type, "First representation"));
    config->push_back(CRP::Obj("representation2", type, "Second representation"));
    config->push_back(CRP::Int("learning", "Which representation to learn (0=both)", 0).range(0, 2));
  }

  void configure(Configuration& config) override {
    r1_ = &config.require<Representation>("representation1");
    r2_ = &config.require<Representation>("representation2");
    learning_ = config.get<int>("learning");
    if (r1_->outputs() != r2_->outputs()) {
      throw ConfigError("representation1 has " + std::to_string(r1_->outputs()) + " outputs but representation2 has " +
                            std::to_string(r2_->outputs()),
                        path());
    }
  }

  size_t outputs() const override { return r1_->outputs(); }

  double value(const Projection& p) const override { return r1_->value(p) + r2_->value(p); }

  void read(const Projection& p, Vector* result) const override {
    r1_->read(p, result);
    r2_->read(p, &other_);
    *result += other_;
  }

  void update(const Projection& p, double delta) override {
    if (learning_ == 0) {
      r1_->update(p, delta / 2);
      r2_->update(p, delta / 2);
    } else {
      learner()->update(p, delta);
    }
  }

  void update(const Projection& p, const Vector& delta) override {
    if (learning_ == 0) {
      half_ = delta / 2;
      r1_->update(p, half_);
      r2_->update(p, half_);
    } else {
      learner()->update(p, delta);
    }
  }

  void write(const Projection& p, const Vector& target, double alpha) override {
    r1_->read(p, &a_);
    r2_->read(p, &b_);
    if (learning_ == 1) {
      residual_ = target - b_;
      r1_->write(p, residual_, alpha);
    } else if (learning_ == 2) {
      residual_ = target - a_;
      r2_->write(p, residual_, alpha);
    } else {
      // Each moves halfway: a + (target - a - b) / 2 and b + (target - a - b) / 2.
      residual_ = a_ + (target - a_ - b_) / 2;
      r1_->write(p, residual_, alpha);
      residual_ = b_ + (target - a_ - b_) / 2;
      r2_->write(p, residual_, alpha);
    }
  }

  void finalize() override {
    if (learning_ != 2) r1_->finalize();
    if (learning_ != 1) r2_->finalize();
  }

 private:
  Representation* learner() const { return learning_ == 1 ? r1_ : r2_; }

  Representation* r1_ = nullptr;
  Representation* r2_ = nullptr;
  int learning_ = 0;
  mutable Vector other_;
  Vector a_, b_, residual_, half_;
};

GRL_REGISTER_TYPE(AdditiveRepresentation, "representation/additive", "Linear combination of two representations");

}  // namespace
}  // namespace grl
