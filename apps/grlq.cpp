// grlq: the type catalogue. Lists every registered type with its description and parameters, as
// text, JSON (for tools) or Markdown (docs/reference.md).
#include <CLI/CLI.hpp>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "grl/core/configurable.h"
#include "grl/core/text.h"

namespace {

using grl::ParamSpec;
using grl::TypeInfo;

std::string json_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string quote(const std::string& s) { return "\"" + json_escape(s) + "\""; }

std::string json_number(double d) {
  if (std::isinf(d)) return "null";
  return grl::text::format_double(d);
}

std::string range_string(const ParamSpec& p) {
  if (!p.options.empty()) return "{" + grl::text::join(p.options, ", ") + "}";
  if (!p.numeric() && p.kind != grl::ParamKind::kVector) return "";
  if (std::isinf(p.min) && std::isinf(p.max)) return "";
  if (p.kind == grl::ParamKind::kInt && p.min == 0 && p.max == INT_MAX) return ">= 0";
  if (std::isinf(p.max)) return ">= " + grl::text::format_double(p.min);
  if (std::isinf(p.min)) return "<= " + grl::text::format_double(p.max);
  return "[" + grl::text::format_double(p.min) + ", " + grl::text::format_double(p.max) + "]";
}

std::string flags_string(const ParamSpec& p) {
  std::vector<std::string> f;
  if (p.mutability == grl::Mutability::kOnline) f.push_back("online");
  if (p.mutability == grl::Mutability::kSystem) f.push_back("system");
  if (p.is_object()) f.push_back(p.optional ? "optional" : "required");
  return grl::text::join(f, ", ");
}

void print_text(const TypeInfo& t) {
  std::cout << t.name << "\n  " << t.description << "\n";
  if (!t.aliases.empty()) std::cout << "  Also accepted as: " << grl::text::join(t.aliases, ", ") << "\n";
  const grl::ConfigurationRequest r = t.request("");
  bool any = false;
  for (const ParamSpec& p : r) {
    if (p.provided()) continue;
    if (!any) std::cout << "\nRequested parameters:\n";
    any = true;
    std::cout << "  " << std::left << std::setw(22) << p.name << std::setw(30) << p.type_string()
              << std::setw(14) << (p.default_string().empty() ? "-" : p.default_string()) << p.description;
    const std::string range = range_string(p), flags = flags_string(p);
    if (!range.empty()) std::cout << " " << range;
    if (!flags.empty()) std::cout << " (" << flags << ")";
    std::cout << "\n";
  }
  bool provided = false;
  for (const ParamSpec& p : r) {
    if (!p.provided()) continue;
    if (!provided) std::cout << "\nProvided parameters:\n";
    provided = true;
    std::cout << "  " << std::left << std::setw(22) << p.name << std::setw(30) << p.type_string()
              << p.description << "\n";
  }
}

void print_json(const std::vector<const TypeInfo*>& types) {
  std::cout << "[\n";
  for (size_t i = 0; i < types.size(); ++i) {
    const TypeInfo& t = *types[i];
    std::cout << "  {\"name\": " << quote(t.name) << ", \"description\": " << quote(t.description)
              << ", \"aliases\": [";
    for (size_t a = 0; a < t.aliases.size(); ++a) std::cout << (a ? ", " : "") << quote(t.aliases[a]);
    std::cout << "], \"parameters\": [";
    const grl::ConfigurationRequest r = t.request("");
    bool first = true;
    for (const ParamSpec& p : r) {
      std::cout << (first ? "" : ",") << "\n    {\"name\": " << quote(p.name)
                << ", \"kind\": " << quote(grl::kind_name(p.kind)) << ", \"type\": " << quote(p.type_string())
                << ", \"mutability\": " << quote(grl::mutability_name(p.mutability))
                << ", \"description\": " << quote(p.description);
      if (!p.provided()) {
        std::cout << ", \"optional\": " << (p.optional ? "true" : "false");
        if (!p.is_object()) std::cout << ", \"default\": " << quote(p.default_string());
        if (p.numeric() || p.kind == grl::ParamKind::kVector)
          std::cout << ", \"min\": " << json_number(p.min) << ", \"max\": " << json_number(p.max);
        if (!p.options.empty()) {
          std::cout << ", \"options\": [";
          for (size_t o = 0; o < p.options.size(); ++o) std::cout << (o ? ", " : "") << quote(p.options[o]);
          std::cout << "]";
        }
      }
      std::cout << "}";
      first = false;
    }
    std::cout << (first ? "" : "\n  ") << "]}" << (i + 1 < types.size() ? "," : "") << "\n";
  }
  std::cout << "]\n";
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

void print_markdown(const std::vector<const TypeInfo*>& types) {
  std::cout << "# GRL type reference\n\n"
            << "Generated by `grlq --markdown`; a test checks that it matches the registry. "
            << "Every type below can be used as `type:` in a configuration. Parameter types are "
            << "written `kind.role`; object parameters accept any type whose name starts with the "
            << "kind. *system* parameters left out take the value provided under their role when "
            << "exactly one object provides it; *online* parameters can change while running.\n\n";
  std::map<std::string, std::vector<const TypeInfo*>> groups;
  for (const TypeInfo* t : types) groups[t->name.substr(0, t->name.find('/'))].push_back(t);
  std::cout << "## Contents\n\n";
  for (const auto& [kind, list] : groups) {
    std::cout << "- " << kind << ":";
    for (const TypeInfo* t : list) std::cout << " [`" << t->name << "`](#" << [&] {
        std::string a;
        for (char c : t->name) if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') a += c;
        return a;
      }() << ")";
    std::cout << "\n";
  }
  for (const auto& [kind, list] : groups) {
    std::cout << "\n## " << kind << "\n";
    for (const TypeInfo* t : list) {
      std::cout << "\n### " << t->name << "\n\n" << t->description << "\n";
      if (!t->aliases.empty()) {
        std::cout << "\nAlso accepted as:";
        for (const auto& a : t->aliases) std::cout << " `" << a << "`";
        std::cout << "\n";
      }
      const grl::ConfigurationRequest r = t->request("");
      bool any = false;
      for (const ParamSpec& p : r) {
        if (p.provided()) continue;
        if (!any) {
          std::cout << "\n| parameter | type | default | range | flags | description |\n"
                    << "|---|---|---|---|---|---|\n";
          any = true;
        }
        std::cout << "| `" << p.name << "` | `" << md_cell(p.type_string()) << "` | "
                  << md_cell(p.default_string()) << " | " << md_cell(range_string(p)) << " | "
                  << flags_string(p) << " | " << md_cell(p.description) << " |\n";
      }
      bool provided = false;
      for (const ParamSpec& p : r) {
        if (!p.provided()) continue;
        if (!provided) {
          std::cout << "\nProvided:\n\n| parameter | type | description |\n|---|---|---|\n";
          provided = true;
        }
        std::cout << "| `" << p.name << "` | `" << md_cell(p.type_string()) << "` | "
                  << md_cell(p.description) << " |\n";
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"grlq: list GRL types and their parameters"};
  std::string prefix;
  bool json = false, markdown = false, roles = false;
  app.add_option("prefix", prefix, "Type name or prefix (e.g. predictor/sarsa, projector)");
  app.add_flag("--json", json, "Machine-readable output");
  app.add_flag("--markdown", markdown, "Markdown reference (docs/reference.md)");
  app.add_flag("-r,--roles", roles, "List the roles used in parameter types");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Usage errors exit with 1 like configuration errors; --help and --version with 0.
    return app.exit(e) == 0 ? 0 : 1;
  }
  const grl::Registry& registry = grl::Registry::instance();
  if (roles) {
    std::set<std::string> all;
    for (const TypeInfo* t : registry.types())
      for (const ParamSpec& p : t->request(""))
        if (!p.role.empty()) all.insert(p.base + "." + p.role);
    for (const auto& r : all) std::cout << r << "\n";
    return 0;
  }
  std::vector<const TypeInfo*> types;
  if (const TypeInfo* exact = registry.find(prefix); exact && !prefix.empty()) {
    types.push_back(exact);
  } else {
    types = registry.types_with_prefix(prefix);
    if (types.empty() && !prefix.empty()) {
      try {
        types.push_back(&registry.resolve(prefix));
      } catch (const grl::ConfigError& e) {
        std::cerr << "grlq: " << e.what() << std::endl;
        return 1;
      }
    }
  }
  if (json) {
    print_json(types);
  } else if (markdown) {
    print_markdown(types);
  } else if (types.size() == 1) {
    print_text(*types.front());
  } else {
    size_t width = 0;
    for (const TypeInfo* t : types) width = std::max(width, t->name.size());
    for (const TypeInfo* t : types)
      std::cout << std::left << std::setw(static_cast<int>(width + 2)) << t->name << t->description << "\n";
  }
  return 0;
}
