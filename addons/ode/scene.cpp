#include "scene.h"

#include <muParser.h>
#include <tinyxml2.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "grl/core/log.h"
#include "grl/core/text.h"

namespace grl::ode {

// --- XmlNode --------------------------------------------------------------------------------

const XmlNode* XmlNode::child(std::string_view n) const {
  for (const XmlNode& c : children)
    if (c.name == n) return &c;
  return nullptr;
}

std::vector<const XmlNode*> XmlNode::all(std::string_view n) const {
  std::vector<const XmlNode*> out;
  for (const XmlNode& c : children)
    if (c.name == n) out.push_back(&c);
  return out;
}

ConfigError XmlNode::error(const std::string& message) const {
  return ConfigError("<" + name + ">: " + message, "", location());
}

const XmlNode& XmlNode::section(std::string_view n) const {
  const XmlNode* c = child(n);
  if (c == nullptr) throw error("expected a <" + std::string(n) + "> element, found none");
  return *c;
}

std::string XmlNode::str(std::string_view n) const {
  const XmlNode* c = child(n);
  if (c == nullptr) throw error("expected a <" + std::string(n) + "> property, found none");
  if (!c->property) throw c->error("expected a value, found child elements");
  return c->text;
}

std::string XmlNode::str(std::string_view n, const std::string& fallback) const {
  const XmlNode* c = child(n);
  return c && c->property ? c->text : fallback;
}

bool parse_number(std::string_view s, double* value) {
  return text::parse_double(text::trim(s), value);
}

double XmlNode::number(std::string_view n) const {
  const std::string s = str(n);
  double v;
  if (!parse_number(s, &v))
    throw child(n)->error("expected a number (or an expression over numeric constants), found '" +
                          s + "'");
  return v;
}

double XmlNode::number(std::string_view n, double fallback) const {
  return has(n) ? number(n) : fallback;
}

int XmlNode::integer(std::string_view n) const {
  const std::string s = text::trim(str(n));
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (end == s.c_str()) throw child(n)->error("expected an integer, found '" + s + "'");
  return static_cast<int>(v);
}

int XmlNode::integer(std::string_view n, int fallback) const {
  return has(n) ? integer(n) : fallback;
}

bool XmlNode::boolean(std::string_view n, bool fallback) const {
  if (!has(n)) return fallback;
  std::string s = text::trim(str(n));
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s == "true" || s == "yes") return true;
  if (s == "false" || s == "no") return false;
  return integer(n) != 0;
}

namespace {

namespace fs = std::filesystem;

// Characters of names in expressions: muParser's defaults plus '.', '@' and '~' (sensor names
// such as robot.hip.angle, robot.foot.x@robot.torso and robot.hip.angle~).
constexpr const char* kNameChars =
    "0123456789_abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ.@~";

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '@' ||
         c == '~';
}

// --- Reading XML ----------------------------------------------------------------------------

XmlNode convert(const tinyxml2::XMLElement* e, const std::string& file) {
  XmlNode node;
  node.name = e->Name();
  node.file = file;
  node.line = e->GetLineNum();
  if (const char* verbose = e->Attribute("verbose")) {
    const std::string v = verbose;
    if (v != "false" && v != "0")
      log::notice(file, node.name + " (line " + std::to_string(node.line) + "): " + v);
  }
  const tinyxml2::XMLNode* first = e->FirstChild();
  while (first && first->ToComment()) first = first->NextSibling();
  if (first && first->ToText()) {
    node.property = true;
    node.text = text::trim(first->Value());
    return node;
  }
  bool any_element = false;
  for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    node.children.push_back(convert(c, file));
    any_element = true;
  }
  node.property = !any_element;
  return node;
}

XmlNode read_file(const std::string& filename) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(filename.c_str()) != tinyxml2::XML_SUCCESS) {
    const int line = doc.ErrorLineNum();
    throw ConfigError(std::string("cannot read scene file: ") + doc.ErrorStr(), "",
                      {filename, line, 0});
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "configuration") {
    throw ConfigError(std::string("expected the root element <configuration>, found <") +
                          (root ? root->Name() : "") + ">",
                      "", {filename, root ? root->GetLineNum() : 0, 0});
  }
  return convert(root, filename);
}

// --- Includes (facts 3.1) --------------------------------------------------------------------

bool is_definitions(const XmlNode& n) { return n.name == "constants" || n.name == "strings"; }

XmlNode& ensure_section(XmlNode& root, const std::string& name) {
  for (XmlNode& c : root.children)
    if (c.name == name) {
      c.property = false;
      return c;
    }
  XmlNode n;
  n.name = name;
  n.property = false;
  n.file = root.file;
  n.line = root.line;
  root.children.push_back(std::move(n));
  return root.children.back();
}

XmlNode load_expanded(const std::string& filename, int depth);

// Expands the includes below `node`. The included files' constants and strings entries are
// collected in `definitions` (appended to the root by the caller, so no reference into the tree
// is invalidated while expanding).
void expand_includes(XmlNode& node, std::vector<XmlNode>* definitions, const fs::path& dir,
                     int depth) {
  for (size_t i = 0; i < node.children.size();) {
    XmlNode& c = node.children[i];
    if (c.name != "include" || c.property) {
      expand_includes(c, definitions, dir, depth);
      ++i;
      continue;
    }
    fs::path file = text::trim(c.str("filename"));
    if (file.is_relative()) file = dir / file;
    if (!fs::exists(file)) throw c.error("included file '" + file.string() + "' does not exist");
    XmlNode included = load_expanded(file.string(), depth + 1);
    std::vector<XmlNode> copies;
    const auto paths = c.all("path");
    if (paths.empty()) throw c.error("expected at least one <path>, found none");
    for (const XmlNode* p : paths) {
      const std::string spec = text::trim(p->text);
      const bool all_children = !spec.empty() && spec.back() == '/';
      const XmlNode* at = &included;
      for (const std::string& part : text::split(spec, '/')) {
        if (part.empty()) continue;
        at = at->child(part);
        if (at == nullptr)
          throw p->error("path '" + spec + "' not found in '" + file.string() + "' (no <" + part +
                         ">)");
      }
      if (all_children) {
        for (const XmlNode& k : at->children)
          if (!(at == &included && is_definitions(k))) copies.push_back(k);
      } else if (at != &included && !(is_definitions(*at) && included.child(at->name) == at)) {
        copies.push_back(*at);
      }
    }
    // The included file's constants and strings are appended to the including root.
    for (const XmlNode& k : included.children)
      if (is_definitions(k)) definitions->push_back(k);
    node.children.erase(node.children.begin() + static_cast<long>(i));
    node.children.insert(node.children.begin() + static_cast<long>(i), copies.begin(),
                         copies.end());
    i += copies.size();
  }
}

XmlNode load_expanded(const std::string& filename, int depth) {
  if (depth > 32) throw ConfigError("includes nested more than 32 deep", "", {filename, 0, 0});
  XmlNode root = read_file(filename);
  std::vector<XmlNode> definitions;
  expand_includes(root, &definitions, fs::path(filename).parent_path(), depth);
  for (const XmlNode& d : definitions) {
    XmlNode& target = ensure_section(root, d.name);
    for (const XmlNode& entry : d.children) target.children.push_back(entry);
  }
  return root;
}

// --- Constants and resolution (facts 3.2) ------------------------------------------------------

class Resolver {
 public:
  Resolver() { parser_.DefineNameChars(kNameChars); }

  // Evaluates text as an expression over numeric constants; false if it is not one.
  bool evaluate(const std::string& expr, double* value) {
    if (text::trim(expr).empty()) return false;
    try {
      parser_.SetExpr(expr);
      if (!parser_.GetUsedVar().empty()) return false;
      *value = parser_.Eval();
      return parser_.GetNumResults() == 1;
    } catch (const mu::Parser::exception_type&) {
      return false;
    }
  }

  // Replaces whole names: numeric constants by their values, string constants by their text.
  // Numbers (runs that start with a digit or '.') are left alone, and substituted text is not
  // scanned again.
  std::string substitute(const std::string& s) const {
    std::string out;
    out.reserve(s.size());
    size_t i = 0;
    while (i < s.size()) {
      if (!is_name_char(s[i])) {
        out += s[i++];
        continue;
      }
      size_t j = i;
      while (j < s.size() && is_name_char(s[j])) ++j;
      const std::string token = s.substr(i, j - i);
      const bool number = std::isdigit(static_cast<unsigned char>(token[0])) || token[0] == '.';
      if (!number) {
        if (auto it = numeric_.find(token); it != numeric_.end()) {
          out += format(it->second);
        } else if (auto st = strings_.find(token); st != strings_.end()) {
          out += st->second;
        } else {
          out += token;
        }
      } else {
        out += token;
      }
      i = j;
    }
    return out;
  }

  void define(const XmlNode& c) {
    if (!c.property) throw c.error("a constant must be a value, found child elements");
    double v;
    if (evaluate(c.text, &v)) {
      if (auto it = numeric_.find(c.name); it != numeric_.end()) {
        if (it->second != v)
          log::notice(c.file, "constant '" + c.name + "' redefined as " + format(v) +
                                  "; keeping the first value " + format(it->second));
        return;
      }
      if (strings_.count(c.name)) {
        log::notice(c.file, "constant '" + c.name + "' redefined; keeping the first definition");
        return;
      }
      try {
        parser_.DefineConst(c.name, v);
      } catch (const mu::Parser::exception_type& e) {
        throw c.error("cannot define constant '" + c.name + "': " + e.GetMsg());
      }
      numeric_[c.name] = v;
    } else {
      if (numeric_.count(c.name) || strings_.count(c.name)) {
        log::notice(c.file, "constant '" + c.name + "' redefined; keeping the first definition");
        return;
      }
      strings_[c.name] = substitute(c.text);
    }
  }

  void resolve(XmlNode& n, const std::set<std::string>& literals,
               const std::set<std::string>& protected_nodes) {
    if (protected_nodes.count(n.name)) return;
    if (n.property) {
      if (n.text.empty() || literals.count(n.text)) return;
      double v;
      if (evaluate(n.text, &v)) {
        n.text = format(v);
      } else {
        n.text = substitute(n.text);
      }
      return;
    }
    for (XmlNode& c : n.children) resolve(c, literals, protected_nodes);
  }

  static std::string format(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.20g", v);
    return buf;
  }

 private:
  mu::Parser parser_;
  std::map<std::string, double> numeric_;
  std::map<std::string, std::string> strings_;
};

}  // namespace

XmlNode load_scene(const std::string& filename) {
  XmlNode root = load_expanded(filename, 0);
  Resolver resolver;
  std::set<std::string> literals, protected_nodes;
  for (XmlNode& c : root.children) {
    if (c.name == "strings") {
      for (const XmlNode& s : c.children) {
        if (s.name == "s" || s.name == "string") literals.insert(s.text);
        if (s.name == "n" || s.name == "node") protected_nodes.insert(s.text);
      }
    }
  }
  for (XmlNode& c : root.children)
    if (c.name == "constants")
      for (const XmlNode& k : c.children) resolver.define(k);
  for (XmlNode& c : root.children)
    if (!is_definitions(c)) resolver.resolve(c, literals, protected_nodes);
  if (const XmlNode* v = root.child("version")) {
    double version;
    if (!parse_number(v->text, &version))
      throw v->error("expected a version number, found '" + v->text + "'");
    if (version < 1.1 - 1e-12)
      throw v->error("scene file version " + v->text + " is older than the supported 1.1");
    if (version > 1.1 + 1e-12)
      log::warning(filename, "scene file version " + v->text + " is newer than 1.1");
  }
  return root;
}

}  // namespace grl::ode
