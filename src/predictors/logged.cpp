#include <cmath>

#include "grl/misc/exporter.h"
#include "grl/predictors/predictor.h"

namespace grl {

void LoggedPredictor::request(const std::string& role, ConfigurationRequest* config) {
  config->push_back(CRP::Obj("importer", "importer.static", "Optional importer for pre-training").optional());
  config->push_back(CRP::Obj("exporter", "exporter",
                             "Optional exporter for transition log (supports observation, action, "
                             "reward, next_observation, next_action)")
                        .optional());
}

void LoggedPredictor::configure(Configuration& config) {
  importer_ = config.object<Importer>("importer");
  exporter_ = config.object<Exporter>("exporter");
  const std::vector<std::string> fields = {"observation", "action", "reward", "next_observation",
                                           "next_action"};
  if (importer_) importer_->init(fields);
  if (exporter_) exporter_->init(fields);
}

void LoggedPredictor::reconfigure(const Configuration& config) {
  if (config.get<std::string>("action", "") == "reset") {
    exporter_open_ = false;
    if (importer_) pretrain();
  }
}

void LoggedPredictor::log_transition(const Transition& t) {
  if (exporter_ == nullptr || pretraining_) return;
  if (!exporter_open_) {
    exporter_->open("", false);
    exporter_open_ = true;
  }
  row_.resize(5);
  row_[0] = t.prev_obs;
  row_[1] = t.prev_action;
  row_[2] = Vector::Constant(1, t.reward);
  row_[3] = t.obs;
  if (t.terminal) {
    row_[4] = Vector::Constant(t.prev_action.size(), kNaN);
  } else {
    row_[4] = t.action;
  }
  exporter_->write(row_);
}

void LoggedPredictor::pretrain() {
  importer_->open("");
  std::vector<Vector> row;
  Transition t;
  pretraining_ = true;
  finalize();
  while (importer_->read(&row)) {
    if (row.size() < 5) throw ConfigError("transition log rows need 5 fields", path());
    t.prev_obs = row[0];
    t.prev_action = row[1];
    t.reward = row[2].size() ? row[2][0] : 0;
    t.obs = row[3];
    t.action = row[4];
    t.terminal = row[4].size() == 0 || row[4].hasNaN();
    t.tau = 1;
    update(t);
    if (t.terminal) finalize();
  }
  finalize();
  pretraining_ = false;
}

}  // namespace grl
