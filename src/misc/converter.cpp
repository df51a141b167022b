// converter/state_action_converter: maps vectors between named element layouts.
//
// state_in names the elements of incoming state vectors and state_out the elements (and order)
// of the converted state; every state_out name must occur in state_in. Likewise action_in names
// the elements of the agent's action and action_out the elements of the converted action;
// action_out elements the agent does not provide are 0. Names are comma separated; an empty
// state_out (action_out) leaves states (actions) unchanged.
#include <map>

#include "grl/core/text.h"
#include "grl/misc/converter.h"

namespace grl {
namespace {

std::vector<std::string> names(const std::string& list) {
  std::vector<std::string> out;
  for (const std::string& s : text::split(list, ',')) {
    std::string t = text::trim(s);
    if (!t.empty()) out.push_back(t);
  }
  return out;
}

class StateActionConverter : public Converter {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Str("state_in", "Comma-separated list of state elements in the input vector", ""));
    config->push_back(CRP::Str("state_out", "Comma-separated list of state elements in the output vector", ""));
    config->push_back(CRP::Str("action_in", "Comma-separated list of action elements observed in the input vector", ""));
    config->push_back(CRP::Str("action_out", "Comma-separated list of action elements provided in the output vector", ""));
  }

  void configure(Configuration& config) override {
    state_map_ = map(config.get<std::string>("state_in"), config.get<std::string>("state_out"), "state", true);
    action_map_ = map(config.get<std::string>("action_in"), config.get<std::string>("action_out"), "action", false);
  }

  void convert_state(const Vector& in, Vector* out) const override { convert(state_map_, in, out, "state"); }
  void convert_action(const Vector& in, Vector* out) const override { convert(action_map_, in, out, "action"); }

 private:
  // For every output element, its index in the input (-1 = pad with 0).
  std::vector<int64_t> map(const std::string& in_list, const std::string& out_list, const std::string& what,
                           bool strict) {
    const std::vector<std::string> in = names(in_list), out = names(out_list);
    std::map<std::string, int64_t> index;
    for (size_t i = 0; i < in.size(); ++i) {
      if (!index.emplace(in[i], static_cast<int64_t>(i)).second)
        throw ConfigError("'" + what + "_in' lists '" + in[i] + "' twice", path());
    }
    std::vector<int64_t> m;
    for (const std::string& name : out) {
      auto it = index.find(name);
      if (it == index.end()) {
        if (strict) {
          throw ConfigError("'" + what + "_out' element '" + name + "' is not in '" + what + "_in' (" +
                                text::join(in, ", ") + ")",
                            path(), {}, text::did_you_mean(name, in));
        }
        m.push_back(-1);
      } else {
        m.push_back(it->second);
      }
    }
    min_input_[what == "state" ? 0 : 1] = in.size();
    return m;
  }

  void convert(const std::vector<int64_t>& m, const Vector& in, Vector* out, const char* what) const {
    if (m.empty()) {
      *out = in;
      return;
    }
    const size_t need = min_input_[what[0] == 's' ? 0 : 1];
    if (static_cast<size_t>(in.size()) < need) {
      throw ConfigError(std::string("the ") + what + " has " + std::to_string(in.size()) + " elements but " +
                            std::to_string(need) + " are named",
                        path());
    }
    if (out->size() != static_cast<Eigen::Index>(m.size())) out->resize(static_cast<Eigen::Index>(m.size()));
    for (size_t j = 0; j < m.size(); ++j) (*out)[static_cast<Eigen::Index>(j)] = m[j] >= 0 ? in[m[j]] : 0.0;
  }

  std::vector<int64_t> state_map_, action_map_;
  size_t min_input_[2] = {0, 0};
};

GRL_REGISTER_TYPE(StateActionConverter, "converter/state_action_converter",
                  "Configurable which is capable of remapping states and actions");

}  // namespace
}  // namespace grl
