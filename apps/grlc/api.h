// The configurator's JSON API, independent of the HTTP transport (apps/grlc/main.cpp serves it;
// tests call it directly).
//
// A configuration travels as JSON that mirrors the YAML file: a map is an object (an object
// definition when it has a "type" member), a list of objects is an array, and every other value
// is a string holding the YAML text the user typed ("0.2", "[0.31415, 3.1415, 3]",
// "experiment/agent/policy/projector"). The catalogue, validation and YAML output use the same
// core as grld: the type registry with its parameter declarations, and the configuration tree.
//
//   GET  /api/catalogue        every type, its parameters, and role-dependent parameter lists
//   GET  /api/config           the file grlc was started with, as JSON
//   POST /api/validate         {config} -> {ok, yaml, error: {path, param, message, hint}, values}
//   POST /api/save             {file, config} -> writes YAML that grld runs unchanged
//   POST /api/run              {file, config} -> saves, then runs grld on the file
//   GET  /api/status?from=N    the run: state, progress, learning-curve points from index N, and
//                              the pictures its visualizer/file objects wrote so far
//   GET  /api/picture?source=I&file=NAME   one of those pictures (image/png)
//   POST /api/stop             interrupts the run (as Ctrl-C does)
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "json.h"

namespace grlc {

struct Response {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
};

// YAML text <-> configuration JSON (see above). from_yaml throws std::runtime_error on bad YAML.
Json config_from_yaml(const std::string& yaml);
std::string config_to_yaml(const Json& config);

// The catalogue: every registered type with its description, aliases and parameters (as grlq
// --json), plus, under "roles", the parameter list for each requested role that changes it.
Json catalogue();

// Loads the configuration into a configuration tree and instantiates it, as grld does.
// {ok, yaml, error: {path, param, message, hint, line} | null, warnings: [...],
//  values: {"path/param": "resolved value"}} - values of every built object's parameters,
// including defaults, system values and provided values (as far as the build got).
Json validate(const Json& config);

// Where a run's pictures appear: the output directory of one visualizer/file object.
struct PictureSource {
  std::string visualizer;  // object path, e.g. "visualizer"
  std::string directory;   // absolute
};

// One grld child process, with its reported episode lines collected as a learning curve.
class Runner {
 public:
  explicit Runner(std::string grld) : grld_(std::move(grld)) {}
  ~Runner();
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  // Starts `grld --plain file` in `directory` ("" = the current one); `trials` (learning trials
  // per run, 0 = unknown) and `runs` are for progress. False (and `error` set) if a run is
  // active or the process cannot be started.
  // `pictures`: the directories whose PNG files written during the run status() lists.
  bool start(const std::string& file, const std::string& directory, int64_t trials, int64_t runs,
             std::vector<PictureSource> pictures, std::string* error);
  // Sends SIGINT (a second call sends SIGKILL).
  bool stop();
  // {state: idle|running|finished|failed|stopped, exit_code, trials, runs, run, trial, points:
  //  [[run, trial, return], ...] from index `from`, count, stderr, pictures: [{visualizer,
  //  title, file, frame, version, url}, ...]}
  Json status(size_t from) const;
  // The pictures written since the run started: per visualizer and title the newest one (the
  // highest frame number of numbered frames <title>-NNNNNN.png).
  Json pictures() const;
  // Reads picture `name` of source `source` (a name pictures() lists); false if there is none.
  bool picture(size_t source, const std::string& name, std::string* png) const;
  bool running() const;
  // Waits until the process has ended (for tests).
  void wait();

 private:
  void read_output(int out_fd, int err_fd);
  Json pictures_locked() const;

  std::string grld_;
  mutable std::mutex mutex_;
  std::thread reader_;
  pid_t pid_ = -1;
  bool active_ = false, stop_sent_ = false, kill_sent_ = false;
  int exit_code_ = 0;
  std::string state_ = "idle", stderr_, file_;
  int64_t trials_ = 0, runs_ = 1, run_ = 0, last_trial_ = -1;
  std::vector<std::vector<double>> points_;
  std::vector<PictureSource> pictures_;
  std::filesystem::file_time_type started_{};
};

class Api {
 public:
  // `file`: the configuration file grlc edits ("" for none yet); `grld`: the deployer to run.
  Api(std::string file, std::string grld, std::string run_directory = "");

  Response handle(const std::string& method, const std::string& path, const std::string& query,
                  const std::string& body);

  Runner& runner() { return runner_; }
  const std::string& file() const { return file_; }

 private:
  Response config();
  Response save(const Json& request, bool for_run);
  Response run(const Json& request);
  Response picture(const std::string& query);
  // The output directories of the configuration's visualizer/file objects (validated `values`).
  std::vector<PictureSource> picture_sources(const Json& config, const Json& values) const;

  std::string file_, run_directory_;
  std::mutex mutex_;
  std::string catalogue_;  // built once
  Runner runner_;
};

}  // namespace grlc
