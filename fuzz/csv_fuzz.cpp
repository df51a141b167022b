// libFuzzer harness for importer/csv (src/misc/csv.cpp).
//
// The first input byte chooses how the importer is configured (every column into one vector, a
// list of named fields, or the static role whose fields the user supplies); the rest is the file.
// The importer reads it to the end. Errors (grl::Error) are expected for malformed files; a
// crash, a sanitizer report or any other exception is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "grl/core/errors.h"
#include "grl/core/tree.h"
#include "grl/misc/exporter.h"

namespace {

std::string base_name() {
  static const std::string base = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/grl_csv_fuzz_" + std::to_string(getpid());
  }();
  return base;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0 || size > 65536) return -1;
  const std::string base = base_name();
  {
    std::ofstream out(base + ".csv", std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  const unsigned mode = data[0] % 3;
  std::string yaml = "importer:\n  type: importer/csv\n  file: " + base + "\n";
  if (mode == 1) yaml += "  fields: reward, observation, action\n";
  try {
    grl::ConfigTree tree;
    tree.load_string(yaml);
    tree.instantiate();
    auto* importer = tree.get<grl::Importer>("importer");
    importer->init(mode == 2 ? std::vector<std::string>{"observation", "action"}
                             : std::vector<std::string>{});
    importer->open("");
    std::vector<grl::Vector> row;
    for (int n = 0; n < 100000 && importer->read(&row); ++n) {
    }
  } catch (const grl::Error&) {
  }
  std::remove((base + ".csv").c_str());
  return 0;
}
