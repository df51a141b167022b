// libFuzzer harness for the configuration language: YAML loading, merging, references,
// expressions, instantiation of every registered type and write-back (src/core/tree.cpp,
// src/core/expression.cpp).
//
// The input is YAML text. It is loaded and instantiated; if that succeeds the written-back
// configuration is loaded and instantiated again. Every line of the input is also evaluated as
// an expression on its own. Configuration errors (grl::Error and its subclasses) are the expected
// outcome for most inputs; anything else - a crash, a sanitizer report, any other exception
// escaping - is a bug.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/expression.h"
#include "grl/core/errors.h"
#include "grl/core/tree.h"

namespace {

std::optional<grl::Numeric> resolve(const std::string& id) {
  if (id == "s") return grl::Numeric::of(2.5);
  if (id == "v") return grl::Numeric::of(grl::Vector::LinSpaced(3, -1.0, 1.0));
  if (id == "e") return grl::Numeric::of(grl::Vector(0));
  return std::nullopt;
}

void evaluate_lines(std::string_view text) {
  while (!text.empty()) {
    const size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    try {
      grl::evaluate_expression(line, resolve);
    } catch (const grl::Error&) {
    }
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
}

void build(const std::string& yaml) {
  std::string dump;
  try {
    grl::ConfigTree tree;
    tree.load_string(yaml, "fuzz.yaml");
    tree.instantiate();
    dump = tree.dump();
  } catch (const grl::Error&) {
    return;
  }
  try {
    grl::ConfigTree again;
    again.load_string(dump, "dump.yaml");
    again.instantiate();
    again.dump();
  } catch (const grl::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16384) return -1;  // configurations are small; long inputs only slow the search
  const std::string text(reinterpret_cast<const char*>(data), size);
  evaluate_lines(text);
  build(text);
  return 0;
}
