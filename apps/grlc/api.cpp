#include "api.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "grl/core/configurable.h"
#include "grl/core/io.h"
#include "grl/core/text.h"
#include "grl/core/tree.h"

extern char** environ;

namespace grlc {

namespace fs = std::filesystem;
using grl::ParamSpec;

// --- YAML <-> JSON ---------------------------------------------------------------------------

namespace {

Json from_node(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: {
      Json o = Json::object();
      for (auto it = n.begin(); it != n.end(); ++it) o[it->first.Scalar()] = from_node(it->second);
      return o;
    }
    case YAML::NodeType::Sequence: {
      bool scalars = true;
      for (const auto& item : n) scalars = scalars && (item.IsScalar() || item.IsNull());
      if (scalars) {
        std::vector<std::string> parts;
        for (const auto& item : n) parts.push_back(item.IsScalar() ? item.Scalar() : "~");
        return Json("[" + grl::text::join(parts, ", ") + "]");
      }
      Json a = Json::array();
      for (const auto& item : n) a.push_back(from_node(item));
      return a;
    }
    case YAML::NodeType::Scalar:
      return Json(n.Scalar());
    default:
      return Json("");
  }
}

// A value the user typed: a flow sequence of scalars ("[1, 2]") becomes a YAML sequence, anything
// else a scalar with that text.
YAML::Node value_node(const std::string& text) {
  const std::string t = grl::text::trim(text);
  if (!t.empty() && t.front() == '[' && t.back() == ']') {
    try {
      YAML::Node n = YAML::Load(t);
      bool scalars = n.IsSequence();
      if (scalars)
        for (const auto& item : n) scalars = scalars && item.IsScalar();
      if (scalars) {
        n.SetStyle(YAML::EmitterStyle::Flow);
        return n;
      }
    } catch (const YAML::Exception&) {
      // Not YAML (e.g. an expression "[1, 2] * 3"): kept as text.
    }
  }
  return YAML::Node(text);
}

YAML::Node to_node(const Json& j) {
  switch (j.type()) {
    case Json::Type::kObject: {
      YAML::Node m(YAML::NodeType::Map);
      for (const auto& [k, v] : j.members()) {
        if (v.is_null()) continue;
        m[k] = to_node(v);
      }
      return m;
    }
    case Json::Type::kArray: {
      YAML::Node s(YAML::NodeType::Sequence);
      for (const Json& item : j.items()) s.push_back(to_node(item));
      return s;
    }
    case Json::Type::kString:
      return value_node(j.as_string());
    case Json::Type::kNumber:
      return YAML::Node(grl::text::format_double(j.as_number()));
    case Json::Type::kBool:
      return YAML::Node(j.as_bool() ? "1" : "0");
    case Json::Type::kNull:
      return YAML::Node();
  }
  return YAML::Node();
}

}  // namespace

Json config_from_yaml(const std::string& yaml) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("YAML error: ") + e.what());
  }
  if (!root.IsDefined() || root.IsNull()) return Json::object();
  if (!root.IsMap()) throw std::runtime_error("the top level of a configuration must be a map");
  return from_node(root);
}

std::string config_to_yaml(const Json& config) {
  if (!config.is_object() || config.size() == 0) return "{}\n";
  YAML::Emitter out;
  out << to_node(config);
  return std::string(out.c_str()) + "\n";
}

// --- Catalogue -------------------------------------------------------------------------------

namespace {

Json bound(double d) { return std::isinf(d) ? Json() : Json(d); }

Json spec_json(const ParamSpec& p) {
  Json j = Json::object();
  j["name"] = p.name;
  j["kind"] = grl::kind_name(p.kind);
  j["base"] = p.base;
  j["role"] = p.role;
  j["type"] = p.type_string();
  j["mutability"] = grl::mutability_name(p.mutability);
  j["description"] = p.description;
  j["optional"] = p.optional;
  if (!p.is_object() && !p.provided()) j["default"] = p.default_string();
  if (p.numeric() || p.kind == grl::ParamKind::kVector) {
    j["min"] = bound(p.min);
    j["max"] = bound(p.max);
  }
  if (!p.options.empty()) {
    Json o = Json::array();
    for (const auto& s : p.options) o.push_back(s);
    j["options"] = o;
  }
  return j;
}

Json request_json(const grl::ConfigurationRequest& r) {
  Json a = Json::array();
  for (const ParamSpec& p : r) a.push_back(spec_json(p));
  return a;
}

}  // namespace

Json catalogue() {
  const grl::Registry& registry = grl::Registry::instance();
  // Every (kind, role) pair an object parameter requests: a type of that kind is built with
  // that role and may declare different parameters for it (e.g. discretizer/uniform's range).
  std::set<std::pair<std::string, std::string>> requested;
  for (const grl::TypeInfo* t : registry.types())
    for (const ParamSpec& p : t->request(""))
      if (p.is_object() && !p.role.empty()) requested.emplace(p.base, p.role);
  Json types = Json::array();
  for (const grl::TypeInfo* t : registry.types()) {
    Json j = Json::object();
    j["name"] = t->name;
    j["description"] = t->description;
    Json aliases = Json::array();
    for (const auto& a : t->aliases) aliases.push_back(a);
    j["aliases"] = aliases;
    const Json params = request_json(t->request(""));
    const std::string plain = params.dump();
    j["parameters"] = params;
    Json roles = Json::object();
    for (const auto& [base, role] : requested) {
      if (!t->is_a(base) || roles.has(role)) continue;
      Json r = request_json(t->request(role));
      if (r.dump() != plain) roles[role] = r;
    }
    j["roles"] = roles;
    types.push_back(j);
  }
  return types;
}

// --- Validation ------------------------------------------------------------------------------

namespace {

// Every object definition in the configuration JSON: (path, type name), in document order.
void object_paths(const Json& j, const std::string& path,
                  std::vector<std::pair<std::string, std::string>>* out) {
  if (j.is_object()) {
    if (const Json* t = j.find("type"); t && t->is_string() && !path.empty())
      out->emplace_back(path, t->as_string());
    for (const auto& [k, v] : j.members()) object_paths(v, path.empty() ? k : path + "/" + k, out);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.items().size(); ++i)
      object_paths(j.items()[i], path + "/" + std::to_string(i), out);
  }
}

// The parameter a message is about, when the error is reported at its object.
std::string parameter_of(const std::string& message) {
  static const std::vector<std::string> patterns = {"missing required parameter '",
                                                    "system parameter '"};
  for (const std::string& p : patterns) {
    const size_t at = message.find(p);
    if (at == std::string::npos) continue;
    const size_t start = at + p.size(), end = message.find('\'', start);
    if (end != std::string::npos) return message.substr(start, end - start);
  }
  return "";
}

}  // namespace

Json validate(const Json& config) {
  Json result = Json::object();
  const std::string yaml = config_to_yaml(config);
  result["yaml"] = yaml;
  result["error"] = Json();
  grl::ConfigTree tree;
  bool ok = true;
  try {
    tree.load_string(yaml, "");
    tree.instantiate();
    if (!tree.has("experiment")) {
      throw grl::ConfigError("the configuration has no top-level 'experiment' to run", "");
    }
  } catch (const grl::ConfigError& e) {
    ok = false;
    Json err = Json::object();
    std::string path = e.path();
    const std::string param = parameter_of(e.message());
    if (!param.empty()) path = path.empty() ? param : path + "/" + param;
    err["path"] = path;
    err["message"] = e.message();
    err["hint"] = e.hint();
    err["line"] = e.location().line;
    err["text"] = std::string(e.what());
    result["error"] = err;
  } catch (const std::exception& e) {
    ok = false;
    Json err = Json::object();
    err["path"] = "";
    err["message"] = std::string(e.what());
    err["hint"] = "";
    err["line"] = 0;
    err["text"] = std::string(e.what());
    result["error"] = err;
  }
  result["ok"] = ok;
  Json warnings = Json::array();
  for (const auto& w : tree.warnings()) warnings.push_back(w);
  result["warnings"] = warnings;

  // Resolved values of the objects built so far (a failed build stops at its first error).
  Json values = Json::object();
  std::vector<std::pair<std::string, std::string>> objects;
  object_paths(config, "", &objects);
  const grl::Registry& registry = grl::Registry::instance();
  for (const auto& [path, type] : objects) {
    const grl::Configurable* object = tree.find(path);
    if (object == nullptr || object->path() != path) continue;
    for (const ParamSpec& p : object->current_request()) {
      const grl::Value* v =
          p.provided() ? object->configuration().find(p.name) : tree.value(path + "/" + p.name);
      if (v == nullptr) v = object->configuration().find(p.name);
      if (v == nullptr || std::holds_alternative<std::monostate>(*v)) continue;
      values[path + "/" + p.name] = grl::value_to_string(*v);
    }
    (void)registry;
  }
  result["values"] = values;
  return result;
}

// --- Runner ----------------------------------------------------------------------------------

Runner::~Runner() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (active_ && pid_ > 0) ::kill(pid_, SIGKILL);
  }
  if (reader_.joinable()) reader_.join();
}

bool Runner::start(const std::string& file, const std::string& directory, int64_t trials,
                   int64_t runs, std::vector<PictureSource> pictures, std::string* error) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (active_) {
    *error = "an experiment is already running; stop it first";
    return false;
  }
  if (reader_.joinable()) reader_.join();
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0) {
    *error = std::string("cannot create a pipe: ") + std::strerror(errno);
    return false;
  }
  if (::pipe2(err, O_CLOEXEC) != 0) {
    ::close(out[0]);
    ::close(out[1]);
    *error = std::string("cannot create a pipe: ") + std::strerror(errno);
    return false;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  if (!directory.empty()) posix_spawn_file_actions_addchdir_np(&actions, directory.c_str());
  const std::string absolute = fs::absolute(file).string();
  std::vector<std::string> argv = {grld_, "--plain", absolute};
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, grld_.c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  ::close(err[1]);
  if (rc != 0) {
    ::close(out[0]);
    ::close(err[0]);
    *error = "cannot start '" + grld_ + "': " + std::strerror(rc);
    return false;
  }
  pid_ = pid;
  active_ = true;
  stop_sent_ = kill_sent_ = false;
  exit_code_ = 0;
  state_ = "running";
  stderr_.clear();
  file_ = file;
  trials_ = trials;
  runs_ = std::max<int64_t>(1, runs);
  run_ = 0;
  last_trial_ = -1;
  points_.clear();
  pictures_ = std::move(pictures);
  started_ = fs::file_time_type::clock::now();
  reader_ = std::thread([this, o = out[0], e = err[0]] { read_output(o, e); });
  return true;
}

void Runner::read_output(int out_fd, int err_fd) {
  std::string line_buffer;
  pollfd fds[2] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
  int open = 2;
  char buf[4096];
  while (open > 0) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = ::read(fds[k].fd, buf, sizeof(buf));
      if (n <= 0) {
        ::close(fds[k].fd);
        fds[k].fd = -1;
        --open;
        continue;
      }
      std::lock_guard<std::mutex> lock(mutex_);
      if (k == 1) {
        stderr_.append(buf, static_cast<size_t>(n));
        if (stderr_.size() > 16384) stderr_.erase(0, stderr_.size() - 16384);
        continue;
      }
      line_buffer.append(buf, static_cast<size_t>(n));
      size_t nl;
      while ((nl = line_buffer.find('\n')) != std::string::npos) {
        const std::string line = line_buffer.substr(0, nl);
        line_buffer.erase(0, nl + 1);
        // Episode lines (config facts 4.1): trial, steps, return, ... ; the header and the
        // final text plot do not parse as numbers.
        std::istringstream is(line);
        std::string trial_s, steps_s, return_s;
        double trial = 0, steps = 0, ret = 0;
        if (!(is >> trial_s >> steps_s >> return_s)) continue;
        if (!grl::text::parse_double(trial_s, &trial) ||
            !grl::text::parse_double(steps_s, &steps) || !grl::text::parse_double(return_s, &ret))
          continue;
        if (static_cast<int64_t>(trial) < last_trial_) ++run_;  // trial numbers restart per run
        last_trial_ = static_cast<int64_t>(trial);
        points_.push_back({static_cast<double>(run_), trial, ret});
      }
    }
  }
  int status = 0;
  ::waitpid(pid_, &status, 0);
  std::lock_guard<std::mutex> lock(mutex_);
  exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  if (stop_sent_) {
    state_ = "stopped";
  } else {
    state_ = exit_code_ == 0 ? "finished" : "failed";
  }
  active_ = false;
  pid_ = -1;
}

bool Runner::stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!active_ || pid_ <= 0) return false;
  if (!stop_sent_) {
    stop_sent_ = true;
    ::kill(pid_, SIGINT);
  } else if (!kill_sent_) {
    kill_sent_ = true;
    ::kill(pid_, SIGKILL);
  }
  return true;
}

bool Runner::running() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return active_;
}

void Runner::wait() {
  std::thread t;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    t.swap(reader_);
  }
  if (t.joinable()) t.join();
}

Json Runner::status(size_t from) const {
  std::lock_guard<std::mutex> lock(mutex_);
  Json j = Json::object();
  j["state"] = state_;
  j["exit_code"] = exit_code_;
  j["file"] = file_;
  j["trials"] = trials_;
  j["runs"] = runs_;
  j["run"] = run_;
  j["trial"] = last_trial_;
  j["count"] = points_.size();
  Json pts = Json::array();
  for (size_t i = from; i < points_.size(); ++i) {
    Json p = Json::array();
    for (double d : points_[i]) p.push_back(d);
    pts.push_back(p);
  }
  j["points"] = pts;
  j["stderr"] = stderr_;
  j["pictures"] = pictures_locked();
  return j;
}

namespace {

// "value-000012" -> ("value", 12); "value" -> ("value", 0).
std::pair<std::string, int64_t> split_frame(const std::string& stem) {
  const size_t dash = stem.rfind('-');
  if (dash == std::string::npos || stem.size() - dash - 1 < 6) return {stem, 0};
  int64_t frame = 0;
  for (size_t i = dash + 1; i < stem.size(); ++i) {
    if (stem[i] < '0' || stem[i] > '9') return {stem, 0};
    frame = frame * 10 + (stem[i] - '0');
  }
  return {stem.substr(0, dash), frame};
}

std::string url_encode(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

// A file name a picture request may name: a PNG directly in the source directory.
bool plain_png_name(const std::string& name) {
  return name.size() > 4 && name.find('/') == std::string::npos && name[0] != '.' &&
         name.compare(name.size() - 4, 4, ".png") == 0;
}

}  // namespace

Json Runner::pictures() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pictures_locked();
}

Json Runner::pictures_locked() const {
  Json list = Json::array();
  for (size_t s = 0; s < pictures_.size(); ++s) {
    // title -> (frame, file, version) of the newest picture written since the run started.
    std::map<std::string, std::tuple<int64_t, std::string, int64_t>> newest;
    std::error_code ec;
    for (const fs::directory_entry& entry : fs::directory_iterator(pictures_[s].directory, ec)) {
      const std::string name = entry.path().filename().string();
      if (!plain_png_name(name) || !entry.is_regular_file(ec)) continue;
      const fs::file_time_type written = entry.last_write_time(ec);
      if (ec || written < started_) continue;  // left over from an earlier run
      const auto [title, frame] = split_frame(name.substr(0, name.size() - 4));
      const int64_t version = written.time_since_epoch().count();
      auto it = newest.find(title);
      if (it == newest.end() || frame > std::get<0>(it->second))
        newest[title] = {frame, name, version};
    }
    for (const auto& [title, picture] : newest) {
      const auto& [frame, file, version] = picture;
      Json p = Json::object();
      p["visualizer"] = pictures_[s].visualizer;
      p["title"] = title;
      p["file"] = file;
      p["frame"] = frame;
      p["version"] = std::to_string(version);
      p["url"] = "/api/picture?source=" + std::to_string(s) + "&file=" + url_encode(file) +
                 "&v=" + std::to_string(version);
      list.push_back(p);
    }
  }
  return list;
}

bool Runner::picture(size_t source, const std::string& name, std::string* png) const {
  std::string directory;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (source >= pictures_.size() || !plain_png_name(name)) return false;
    directory = pictures_[source].directory;
  }
  std::error_code ec;
  const fs::path file = fs::path(directory) / name;
  if (!fs::is_regular_file(file, ec)) return false;
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  *png = ss.str();
  return in.good() || in.eof();
}

// --- Api -------------------------------------------------------------------------------------

namespace {

Response json_response(const Json& j, int status = 200) {
  return {status, "application/json", j.dump()};
}

Response error_response(int status, const std::string& message) {
  Json j = Json::object();
  j["ok"] = false;
  j["message"] = message;
  return json_response(j, status);
}

std::string query_value(const std::string& query, const std::string& key) {
  for (const std::string& part : grl::text::split(query, '&')) {
    const size_t eq = part.find('=');
    if (part.substr(0, eq) == key) return eq == std::string::npos ? "" : part.substr(eq + 1);
  }
  return "";
}

// A top-level experiment's integer parameter as written (for progress), else `fallback`.
int64_t experiment_int(const Json& config, const std::string& name, int64_t fallback) {
  const Json& v = config.at("experiment").at(name);
  double d;
  if (v.is_string() && grl::text::parse_double(grl::text::trim(v.as_string()), &d)) {
    return static_cast<int64_t>(d);
  }
  return fallback;
}

}  // namespace

Api::Api(std::string file, std::string grld, std::string run_directory)
    : file_(std::move(file)), run_directory_(std::move(run_directory)), runner_(std::move(grld)) {}

Response Api::handle(const std::string& method, const std::string& path, const std::string& query,
                     const std::string& body) {
  try {
    if (method == "GET" && path == "/api/catalogue") {
      std::lock_guard<std::mutex> lock(mutex_);
      if (catalogue_.empty()) catalogue_ = catalogue().dump();
      return {200, "application/json", catalogue_};
    }
    if (method == "GET" && path == "/api/config") return config();
    if (method == "GET" && path == "/api/status") {
      const std::string from = query_value(query, "from");
      return json_response(runner_.status(from.empty() ? 0 : std::stoul(from)));
    }
    if (method == "GET" && path == "/api/picture") return picture(query);
    if (method == "POST" && path == "/api/stop") {
      Json j = Json::object();
      j["ok"] = runner_.stop();
      return json_response(j);
    }
    if (method != "POST") return error_response(404, "no such API call: " + method + " " + path);
    Json request;
    try {
      request = Json::parse(body);
    } catch (const std::exception& e) {
      return error_response(400, e.what());
    }
    if (path == "/api/validate") {
      std::lock_guard<std::mutex> lock(mutex_);
      return json_response(validate(request.at("config")));
    }
    if (path == "/api/save") return save(request, false);
    if (path == "/api/run") return run(request);
    return error_response(404, "no such API call: " + method + " " + path);
  } catch (const std::exception& e) {
    return error_response(500, e.what());
  }
}

Response Api::config() {
  Json j = Json::object();
  j["file"] = file_;
  j["config"] = Json::object();
  j["message"] = "";
  std::error_code ec;
  if (!file_.empty() && fs::is_regular_file(file_, ec)) {
    std::ifstream in(file_);
    std::stringstream ss;
    ss << in.rdbuf();
    try {
      j["config"] = config_from_yaml(ss.str());
    } catch (const std::exception& e) {
      j["message"] = "cannot read '" + file_ + "': " + e.what();
    }
  } else if (!file_.empty()) {
    j["message"] = "'" + file_ + "' does not exist yet; it is written on save";
  }
  return json_response(j);
}

Response Api::save(const Json& request, bool for_run) {
  std::string file = request.at("file").str(file_);
  if (file.empty()) return error_response(400, "no file name to save to");
  const Json& config = request.at("config");
  if (!config.is_object())
    return error_response(400, "expected {file, config} with a config object");
  Json result;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    result = validate(config);
  }
  if (for_run && !result.at("ok").as_bool()) {
    result["saved"] = false;
    return json_response(result);
  }
  try {
    grl::write_file_atomically(file, result.at("yaml").as_string());
  } catch (const std::exception& e) {
    return error_response(500, e.what());
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    file_ = file;
  }
  result["saved"] = true;
  result["file"] = file;
  return json_response(result);
}

Response Api::run(const Json& request) {
  Response saved = save(request, true);
  if (saved.status != 200) return saved;
  Json result = Json::parse(saved.body);
  if (!result.at("saved").as_bool()) {
    result["started"] = false;
    return json_response(result);
  }
  const Json& config = request.at("config");
  // Reported episodes are numbered by the learning trials before them (config facts 4.1), so
  // progress counts learning trials: `trials` less the test trials among them.
  int64_t trials = experiment_int(config, "trials", 0);
  const int64_t interval = experiment_int(config, "test_interval", -1);
  if (trials > 0 && interval >= 0)
    trials -= trials > interval ? (trials - interval - 1) / (interval + 1) + 1 : 0;
  std::string error;
  const bool started = runner_.start(result.at("file").as_string(), run_directory_, trials,
                                     experiment_int(config, "runs", 1),
                                     picture_sources(config, result.at("values")), &error);
  result["started"] = started;
  result["message"] = error;
  return json_response(result);
}

std::vector<PictureSource> Api::picture_sources(const Json& config, const Json& values) const {
  std::vector<std::pair<std::string, std::string>> objects;
  object_paths(config, "", &objects);
  std::error_code ec;
  const fs::path base =
      fs::absolute(run_directory_.empty() ? fs::path(".") : fs::path(run_directory_), ec);
  std::vector<PictureSource> sources;
  for (const auto& [path, type] : objects) {
    const grl::TypeInfo* t = grl::Registry::instance().find(type);
    if (t == nullptr || t->name != "visualizer/file") continue;
    const Json* output = values.find(path + "/output");
    const std::string dir = output && output->is_string() ? output->as_string() : "visualizations";
    sources.push_back({path, (base / dir).lexically_normal().string()});
  }
  return sources;
}

Response Api::picture(const std::string& query) {
  const std::string source = query_value(query, "source");
  size_t index = 0;
  try {
    index = std::stoul(source);
  } catch (const std::exception&) {
    return error_response(400, "expected ?source=N&file=NAME.png");
  }
  std::string png;
  if (!runner_.picture(index, query_value(query, "file"), &png))
    return error_response(404, "no such picture");
  return {200, "image/png", png};
}

}  // namespace grlc
