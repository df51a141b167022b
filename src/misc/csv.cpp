// exporter/csv and importer/csv (config facts 4.7, 4.8): transition logs as comma-separated
// values.
//
// Files are written to "<name>.part" and renamed to "<name>" when complete (at close(), at the
// start of the next run of the same variant, or when the exporter is destroyed), so an
// interrupted run never leaves a half-written file under the final name.
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "grl/core/component.h"
#include "grl/core/text.h"
#include "grl/misc/exporter.h"

namespace grl {
namespace {

std::string errno_text() { return errno ? std::strerror(errno) : "I/O error"; }

class CsvExporter : public Exporter {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Str("file", "Output base filename", ""));
    config->push_back(
        CRP::Str("fields", "Comma-separated list of fields to write (empty = all)", ""));
    config->push_back(
        CRP::Str("style", "Header style", "line").options({"none", "line", "meshup"}));
    config->push_back(
        CRP::Str("variant", "Variant to export", "all").options({"test", "learn", "all"}));
    config->push_back(CRP::Int("enabled", "Enable writing to output file", 1).range(0, 1).online());
    config->push_back(CRP::Int("offset", "Number of the first run", 0));
  }

  ~CsvExporter() override {
    for (auto& [name, out] : outputs_) {
      try {
        commit(&out);
      } catch (const Error&) {
        // A destructor cannot report; the data stays in the .part file.
      }
    }
  }

  void configure(Configuration& config) override {
    file_ = config.get<std::string>("file");
    if (file_.empty())
      throw ConfigError("expected an output base filename in 'file', found nothing", path());
    requested_.clear();
    for (const std::string& f : text::split(config.get<std::string>("fields"), ',')) {
      const std::string name = text::trim(f);
      if (!name.empty()) requested_.push_back(name);
    }
    style_ = config.get<std::string>("style");
    variant_ = config.get<std::string>("variant");
    enabled_ = config.get<bool>("enabled");
    offset_ = config.get<int64_t>("offset");
  }

  void reconfigure(const Configuration& config) override {
    if (config.has("enabled")) enabled_ = config.get<bool>("enabled");
    if (config.get<std::string>("action", "") == "reset") {
      // A new run of the experiment: earlier files are complete.
      for (auto& [name, out] : outputs_) commit(&out);
      current_ = nullptr;
    }
  }

  void init(const std::vector<std::string>& fields) override {
    fields_ = fields;
    order_.clear();
    const std::vector<std::string>& wanted = requested_.empty() ? fields : requested_;
    for (const std::string& name : wanted) {
      size_t k = 0;
      while (k < fields.size() && fields[k] != name) ++k;
      if (k == fields.size()) {
        throw ConfigError("Requested unregistered field '" + name + "'" +
                              text::did_you_mean(name, fields) +
                              "; available: " + text::join(fields, ", "),
                          path());
      }
      order_.push_back(k);
    }
  }

  void open(const std::string& variant, bool append) override {
    current_ = nullptr;
    if (!enabled_) return;
    if (variant_ != "all" && !variant.empty() && variant != variant_) return;
    Output& out = outputs_[variant];
    if (!append || !out.stream.is_open()) {
      commit(&out);
      const int64_t n = out.runs_started == 0 ? offset_ : out.number + 1;
      out.number = n;
      ++out.runs_started;
      out.path = file_ + (variant.empty() ? "" : "-" + variant) + "-" + std::to_string(n) + ".csv";
      errno = 0;
      out.stream.open(out.path + ".part", std::ios::out | std::ios::trunc);
      if (!out.stream) throw Error("cannot write '" + out.path + "': " + errno_text());
      out.header_written = false;
    }
    current_ = &out;
  }

  void write(const std::vector<Vector>& values) override {
    if (current_ == nullptr || !enabled_) return;
    if (values.size() != fields_.size()) {
      throw Error(path() + ": expected " + std::to_string(fields_.size()) + " fields, received " +
                  std::to_string(values.size()));
    }
    Output& out = *current_;
    if (!out.header_written) {
      write_header(values, &out.stream);
      out.header_written = true;
    }
    char buf[64];
    bool first = true;
    for (size_t k : order_) {
      for (Eigen::Index j = 0; j < values[k].size(); ++j) {
        std::snprintf(buf, sizeof buf, "%s%11.6f", first ? "" : ", ", values[k][j]);
        out.stream << buf;
        first = false;
      }
    }
    out.stream << '\n';
    if (!out.stream) throw Error("writing '" + out.path + "' failed: " + errno_text());
  }

  void close() override {
    for (auto& [name, out] : outputs_) commit(&out);
    current_ = nullptr;
  }

 private:
  struct Output {
    std::ofstream stream;
    std::string path;
    int64_t number = 0, runs_started = 0;
    bool header_written = false;
  };

  void write_header(const std::vector<Vector>& values, std::ofstream* os) const {
    if (style_ == "none") return;
    std::vector<std::string> columns;
    for (size_t k : order_)
      for (Eigen::Index j = 0; j < values[k].size(); ++j)
        columns.push_back(fields_[k] + "[" + std::to_string(j) + "]");
    if (style_ == "line") {
      *os << text::join(columns, ", ") << '\n';
    } else {
      *os << "COLUMNS:\n";
      for (size_t c = 0; c < columns.size(); ++c)
        *os << columns[c] << (c + 1 < columns.size() ? ",\n" : "\n");
      *os << "DATA:\n";
    }
  }

  static void commit(Output* out) {
    if (!out->stream.is_open()) return;
    out->stream.close();
    const std::string part = out->path + ".part";
    if (!out->stream || std::rename(part.c_str(), out->path.c_str()) != 0) {
      const std::string why = errno_text();
      throw Error("cannot finish '" + out->path + "': " + why);
    }
  }

  std::string file_, style_ = "line", variant_ = "all";
  std::vector<std::string> requested_, fields_;
  std::vector<size_t> order_;
  bool enabled_ = true;
  int64_t offset_ = 0;
  std::map<std::string, Output> outputs_;
  Output* current_ = nullptr;
};

GRL_REGISTER_TYPE(CsvExporter, "exporter/csv", "Comma-separated values exporter");

class CsvImporter : public Importer {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Str("file", "Input base filename", ""));
    config->push_back(CRP::Str("fields", "Comma-separated list of fields to read", ""));
  }

  void configure(Configuration& config) override {
    file_ = config.get<std::string>("file");
    if (file_.empty())
      throw ConfigError("expected an input base filename in 'file', found nothing", path());
    fields_.clear();
    for (const std::string& f : text::split(config.get<std::string>("fields"), ',')) {
      const std::string name = text::trim(f);
      if (!name.empty()) fields_.push_back(name);
    }
    if (role() == "static" && !fields_.empty()) {
      throw ConfigError(
          "Tried to specify fields of static importer (the user of a static importer "
          "supplies them), found '" +
              config.get<std::string>("fields") + "'",
          path());
    }
  }

  void init(const std::vector<std::string>& fields) override {
    if (role() == "static" || fields_.empty()) fields_ = fields;
  }

  void open(const std::string& variant) override {
    const std::string name = file_ + variant + ".csv";
    in_.close();
    in_.clear();
    in_.open(name);
    if (!in_) throw Error("cannot read '" + name + "': " + errno_text());
    file_name_ = name;
    line_number_ = 0;
    has_pending_ = false;
    columns_.clear();
    std::string line;
    if (fields_.empty()) {
      // No field list: skip a header (COLUMNS: ... DATA:, or one line of column names) and read
      // every column into one vector.
      if (!next_line(&line)) return;
      if (text::trim(line) == "COLUMNS:") {
        while (next_line(&line) && text::trim(line) != "DATA:") {
        }
      } else if (numeric_row(line)) {
        pending_ = line;
        has_pending_ = true;
      }
      return;
    }
    if (!next_line(&line) || text::trim(line) != "COLUMNS:") {
      throw ConfigError("CSV file should start with COLUMNS directive ('" + name + "', fields " +
                            text::join(fields_, ", ") + ")",
                        path());
    }
    std::vector<std::string> names;
    bool data = false;
    while (next_line(&line)) {
      std::string n = text::trim(line);
      if (n == "DATA:") {
        data = true;
        break;
      }
      while (!n.empty() && (n.back() == ',' || std::isspace(static_cast<unsigned char>(n.back()))))
        n.pop_back();
      const size_t bracket = n.find('[');
      if (bracket != std::string::npos) n = n.substr(0, bracket);
      names.push_back(text::trim(n));
    }
    if (!data) throw ConfigError("CSV file '" + name + "' has no DATA directive", path());
    column_count_ = names.size();
    columns_.assign(fields_.size(), {});
    for (size_t f = 0; f < fields_.size(); ++f) {
      for (size_t c = 0; c < names.size(); ++c)
        if (names[c] == fields_[f]) columns_[f].push_back(c);
      if (columns_[f].empty()) {
        throw ConfigError("CSV file '" + name + "' has no column for requested field '" +
                              fields_[f] + "'" + text::did_you_mean(fields_[f], names),
                          path());
      }
    }
  }

  bool read(std::vector<Vector>* values) override {
    std::string line;
    do {
      if (!next_line(&line)) return false;
    } while (text::trim(line).empty());
    cells_.clear();
    for (const std::string& cell : text::split(line, ',')) {
      const std::string t = text::trim(cell);
      cells_.push_back(t == "nan" || t == "-nan" ? kNaN : std::atof(t.c_str()));
    }
    if (columns_.empty()) {
      values->resize(1);
      (*values)[0].resize(static_cast<Eigen::Index>(cells_.size()));
      for (size_t c = 0; c < cells_.size(); ++c)
        (*values)[0][static_cast<Eigen::Index>(c)] = cells_[c];
      return true;
    }
    if (cells_.size() < column_count_) {
      throw Error(file_name_ + ":" + std::to_string(line_number_) + ": expected " +
                  std::to_string(column_count_) + " values, found " +
                  std::to_string(cells_.size()));
    }
    values->resize(columns_.size());
    for (size_t f = 0; f < columns_.size(); ++f) {
      Vector& v = (*values)[f];
      v.resize(static_cast<Eigen::Index>(columns_[f].size()));
      for (size_t j = 0; j < columns_[f].size(); ++j)
        v[static_cast<Eigen::Index>(j)] = cells_[columns_[f][j]];
    }
    return true;
  }

 private:
  static bool numeric_row(const std::string& line) {
    const std::string first = text::trim(text::split(line, ',').front());
    double v;
    return first == "nan" || first == "-nan" || text::parse_double(first, &v);
  }

  bool next_line(std::string* line) {
    if (has_pending_) {
      *line = pending_;
      has_pending_ = false;
      return true;
    }
    if (!std::getline(in_, *line)) return false;
    ++line_number_;
    return true;
  }

  std::string file_, file_name_, pending_;
  bool has_pending_ = false;
  std::vector<std::string> fields_;
  std::vector<std::vector<size_t>> columns_;
  std::vector<double> cells_;
  size_t column_count_ = 0;
  int line_number_ = 0;
  std::ifstream in_;
};

GRL_REGISTER_TYPE(CsvImporter, "importer/csv", "Comma-separated values importer");

}  // namespace
}  // namespace grl
