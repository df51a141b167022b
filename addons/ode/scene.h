// Scene files of environment/ode (docs/ode.md): XML read into a small tree, includes expanded,
// constants defined and every property resolved (ODE facts, section 3).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "grl/core/errors.h"

namespace grl::ode {

// One XML element. A *property* holds text (its first child is text, or it is empty); a
// *section* holds child elements. Attributes are ignored (they are notes in scene files).
struct XmlNode {
  std::string name;
  std::string text;
  bool property = true;
  std::vector<XmlNode> children;
  std::string file;
  int line = 0;

  // First child element called `name`, or nullptr.
  const XmlNode* child(std::string_view name) const;
  // Every child element called `name`, in document order.
  std::vector<const XmlNode*> all(std::string_view name) const;

  // Property accessors. The required forms throw ConfigError naming the file and line.
  bool has(std::string_view name) const { return child(name) != nullptr; }
  const XmlNode& section(std::string_view name) const;
  std::string str(std::string_view name) const;
  std::string str(std::string_view name, const std::string& fallback) const;
  double number(std::string_view name) const;
  double number(std::string_view name, double fallback) const;
  int integer(std::string_view name) const;
  int integer(std::string_view name, int fallback) const;
  bool boolean(std::string_view name, bool fallback) const;

  // The location of this element for error messages.
  SourceLocation location() const { return {file, line, 0}; }
  // A ConfigError located at this element: "<element>: message".
  ConfigError error(const std::string& message) const;
};

// Parses a number the way scene files do: the whole text must be a floating-point number.
bool parse_number(std::string_view text, double* value);

// Loads `filename` (root element `configuration`), expands includes recursively, defines the
// constants and resolves every property. Throws ConfigError (with file and line) on bad input.
XmlNode load_scene(const std::string& filename);

}  // namespace grl::ode
