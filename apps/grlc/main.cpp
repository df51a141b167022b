// grlc: the configurator. A local web server (127.0.0.1) whose page builds a configuration as a
// tree, with the catalogue, validation and YAML output of the core library, and runs it with
// grld, showing progress and the learning curve. See docs/grlc.md.
#include <httplib.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "api.h"
#include "web_assets.h"

namespace fs = std::filesystem;

namespace {

// grld next to this executable, else the first one on PATH.
std::string find_grld() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path sibling = self.parent_path() / "grld";
    if (fs::exists(sibling, ec)) return sibling.string();
  }
  if (const char* path = std::getenv("PATH")) {
    std::stringstream ss(path);
    std::string dir;
    while (std::getline(ss, dir, ':')) {
      const fs::path candidate = fs::path(dir) / "grld";
      if (!dir.empty() && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
  }
  return "grld";
}

std::string content_type(const std::string& name) {
  if (name.size() >= 3 && name.compare(name.size() - 3, 3, ".js") == 0) return "text/javascript";
  if (name.size() >= 4 && name.compare(name.size() - 4, 4, ".css") == 0) return "text/css";
  return "text/html; charset=utf-8";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "grlc: the GRL configurator. Serves a web page on 127.0.0.1 that edits FILE as a tree of "
      "typed parameters, validates it as grld does, saves it and runs it with grld."};
  std::string file, web_dir, grld, host = "127.0.0.1";
  int port = 8741;
  app.add_option("file", file, "Configuration file to edit (created on save if it does not exist)");
  app.add_option("-p,--port", port, "TCP port on 127.0.0.1 (0 = any free port)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--grld", grld,
                 "The deployer to run experiments with (default: grld next to grlc)");
  app.add_option("--web", web_dir,
                 "Serve the page from this directory instead of the built-in copy");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  if (grld.empty()) grld = find_grld();

  grlc::Api api(file, grld);
  httplib::Server server;
  auto asset = [&](const std::string& name, httplib::Response& res) {
    std::string body;
    if (!web_dir.empty()) {
      std::ifstream in(fs::path(web_dir) / name);
      std::stringstream ss;
      ss << in.rdbuf();
      body = ss.str();
    } else if (const char* text = grlc::web_asset(name)) {
      body = text;
    }
    if (body.empty()) {
      res.status = 404;
      res.set_content("not found", "text/plain");
      return;
    }
    res.set_header("Cache-Control", "no-cache");
    res.set_content(body, content_type(name));
  };
  server.Get("/",
             [&](const httplib::Request&, httplib::Response& res) { asset("index.html", res); });
  server.Get(
      R"(/(grlc\.js|grlc\.css|index\.html))",
      [&](const httplib::Request& req, httplib::Response& res) { asset(req.matches[1], res); });
  auto api_handler = [&](const httplib::Request& req, httplib::Response& res) {
    std::string query;
    for (const auto& [k, v] : req.params) query += (query.empty() ? "" : "&") + k + "=" + v;
    const grlc::Response r = api.handle(req.method, req.path, query, req.body);
    res.status = r.status;
    res.set_header("Cache-Control", "no-cache");
    res.set_content(r.body, r.content_type);
  };
  server.Get(R"(/api/.*)", api_handler);
  server.Post(R"(/api/.*)", api_handler);

  int bound = port;
  if (port == 0) {
    bound = server.bind_to_any_port(host);
  } else if (!server.bind_to_port(host, port)) {
    bound = -1;
  }
  if (bound <= 0) {
    std::cerr << "grlc: error: cannot listen on " << host << ":" << port
              << " (in use? try --port 0 for any free port)" << std::endl;
    return 1;
  }
  std::cout << "grlc: configurator at http://" << host << ":" << bound << "/";
  if (!file.empty()) std::cout << " editing " << file;
  std::cout << std::endl;
  server.listen_after_bind();
  return 0;
}
