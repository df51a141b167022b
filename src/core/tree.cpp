#include "grl/core/tree.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "expression.h"
#include "grl/core/log.h"
#include "grl/core/text.h"

namespace fs = std::filesystem;

namespace grl {

// One node of the configuration tree: a map (an object when it has a `type` key, else a plain
// section), a list, or a scalar. After instantiation it also holds what it resolved to.
struct TreeNode {
  enum class Kind { kMap, kList, kScalar };
  enum class State { kPending, kBuilding, kDone };

  Kind kind = Kind::kScalar;
  std::string name;
  TreeNode* parent = nullptr;
  std::vector<std::unique_ptr<TreeNode>> children;
  std::string text;  // scalar text, after environment substitution
  SourceLocation loc;      // where the value starts
  SourceLocation key_loc;  // where the key naming it is (the value's location for list items)

  // Instantiation results.
  State state = State::kPending;
  std::unique_ptr<Configurable> owned;  // the object this node defines
  Configurable* object = nullptr;       // the object this node is (owned, referenced or provided)
  TreeNode* target = nullptr;           // the node a reference points to
  Value value;
  const TypeInfo* type = nullptr;       // object nodes
  ConfigurationRequest request;         // object nodes: the declaration used
  const ParamSpec* spec = nullptr;      // parameter nodes: their declaration
  bool provided = false;                // published by its owner after configure
  bool defaulted = false;               // not in the file: default or system value
  bool ignored = false;                 // unknown key accepted with --lenient

  bool is_object_definition() const { return kind == Kind::kMap && find_child("type") != nullptr; }

  TreeNode* find_child(const std::string& key) const {
    for (const auto& c : children)
      if (c->name == key) return c.get();
    return nullptr;
  }

  TreeNode* add_child(std::unique_ptr<TreeNode> child) {
    child->parent = this;
    children.push_back(std::move(child));
    return children.back().get();
  }

  std::string path() const {
    if (parent == nullptr) return "";
    const std::string p = parent->path();
    return p.empty() ? name : p + "/" + name;
  }

  // The node whose children a path continues into: references are followed.
  const TreeNode* traversal() const {
    const TreeNode* n = this;
    for (int guard = 0; n->target && n->target != n && guard < 64; ++guard) n = n->target;
    return n;
  }

  // A copy of the configuration as loaded: nodes added by instantiation are left out.
  std::unique_ptr<TreeNode> clone_source() const {
    auto n = std::make_unique<TreeNode>();
    n->kind = kind;
    n->name = name;
    n->text = text;
    n->loc = loc;
    n->key_loc = key_loc;
    for (const auto& c : children)
      if (!c->defaulted && !c->provided) n->add_child(c->clone_source());
    return n;
  }
};

namespace {

bool yaml_looks_numeric(const std::string& s) {
  double d;
  return text::parse_double(text::trim(s), &d);
}

// $NAME -> environment variable (if set), $@ -> directory of the file being read.
std::string substitute_environment(const std::string& s, const std::string& dir) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '$' || i + 1 >= s.size()) {
      out += s[i];
      continue;
    }
    if (s[i + 1] == '@') {
      out += dir.empty() ? "." : dir;
      ++i;
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(s[i + 1])) || s[i + 1] == '_') {
      size_t j = i + 1;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
      const std::string name = s.substr(i + 1, j - i - 1);
      if (const char* v = std::getenv(name.c_str())) {
        out += v;
        i = j - 1;
        continue;
      }
    }
    out += s[i];
  }
  return out;
}

SourceLocation location_of(const YAML::Mark& mark, const std::string& file) {
  SourceLocation loc;
  loc.file = file;
  if (mark.line >= 0) loc.line = mark.line + 1;
  if (mark.column >= 0) loc.column = mark.column + 1;
  return loc;
}

// "did you mean 'cfg/pendulum/sarsa_tc.yaml'?" for a file that does not exist.
std::string file_hint(const std::string& filename) {
  const fs::path p(filename);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "";
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    names.push_back(
        (p.has_parent_path() ? dir / entry.path().filename() : entry.path().filename()).string());
  }
  return text::did_you_mean(filename, names);
}

struct Loader {
  std::vector<std::string> include_stack;

  // `path` is the tree path the file's contents will have (for messages).
  std::unique_ptr<TreeNode> load_file(const std::string& filename, const std::string& path = "") {
    if (!fs::exists(filename)) {
      throw ConfigError("configuration file '" + filename + "' does not exist", "", {},
                        file_hint(filename));
    }
    std::ifstream in(filename);
    if (!in) throw ConfigError("cannot read configuration file '" + filename + "'");
    std::stringstream ss;
    ss << in.rdbuf();
    return parse(ss.str(), filename, path);
  }

  std::unique_ptr<TreeNode> parse(const std::string& yaml, const std::string& file,
                                  const std::string& path = "") {
    YAML::Node root;
    try {
      // yaml-cpp starts a new document after a complete flow collection ("[1, 2] + [3]" is two
      // documents); anything after the first document would be dropped silently.
      std::vector<YAML::Node> docs = YAML::LoadAll(yaml);
      if (docs.size() > 1) {
        throw ConfigError("YAML syntax error: expected one document, found more text after it", "",
                          location_of(docs[1].Mark(), file));
      }
      if (!docs.empty()) root = docs.front();
    } catch (const YAML::ParserException& e) {
      throw ConfigError("YAML syntax error: " + e.msg, "", location_of(e.mark, file));
    } catch (const YAML::Exception& e) {
      throw ConfigError(std::string("YAML error: ") + e.what(), "", location_of(e.mark, file));
    }
    if (std::find(include_stack.begin(), include_stack.end(), file) != include_stack.end() &&
        !file.empty()) {
      throw ConfigError("include cycle: '" + file + "' includes itself (via " +
                        text::join(include_stack, " -> ") + ")");
    }
    include_stack.push_back(file);
    std::string dir = file.empty() ? "." : fs::path(file).parent_path().string();
    if (dir.empty()) dir = ".";
    auto node = convert(root, "", file, dir, path);
    include_stack.pop_back();
    return node;
  }

  std::unique_ptr<TreeNode> convert(const YAML::Node& y, const std::string& name,
                                    const std::string& file, const std::string& dir,
                                    const std::string& path) {
    auto n = std::make_unique<TreeNode>();
    n->name = name;
    n->loc = location_of(y.Mark(), file);
    n->key_loc = n->loc;
    auto child_path = [&](const std::string& key) { return path.empty() ? key : path + "/" + key; };
    switch (y.Type()) {
      case YAML::NodeType::Map: {
        n->kind = TreeNode::Kind::kMap;
        for (auto it = y.begin(); it != y.end(); ++it) {
          if (!it->first.IsScalar()) {
            throw ConfigError("keys must be plain names", n->path(),
                              location_of(it->first.Mark(), file));
          }
          const std::string key = it->first.Scalar();
          const SourceLocation key_loc = location_of(it->first.Mark(), file);
          if (const TreeNode* first = n->find_child(key)) {
            throw ConfigError("duplicate key '" + key + "' (first defined at line " +
                                  std::to_string(first->key_loc.line) + "); expected each key once",
                              path, key_loc);
          }
          if (key.empty() || key.find('/') != std::string::npos) {
            throw ConfigError("invalid key '" + key + "': keys cannot be empty or contain '/'",
                              path, key_loc);
          }
          auto child = convert(it->second, key, file, dir, child_path(key));
          if (!it->second.IsDefined() || it->second.IsNull()) child->loc = key_loc;
          child->key_loc = key_loc;
          n->add_child(std::move(child));
        }
        break;
      }
      case YAML::NodeType::Sequence: {
        n->kind = TreeNode::Kind::kList;
        size_t i = 0;
        for (const auto& item : y) {
          const std::string key = std::to_string(i++);
          n->add_child(convert(item, key, file, dir, child_path(key)));
        }
        break;
      }
      case YAML::NodeType::Scalar: {
        n->kind = TreeNode::Kind::kScalar;
        n->text = substitute_environment(y.Scalar(), dir);
        // Includes: a value naming an existing .yaml file becomes that file's contents.
        if (text::ends_with(n->text, ".yaml")) {
          fs::path p(n->text);
          if (p.is_relative()) p = fs::path(dir) / p;
          std::error_code ec;
          if (fs::is_regular_file(p, ec)) {
            auto included = load_file(p.lexically_normal().string(), path);
            included->name = name;
            return included;
          }
        }
        break;
      }
      case YAML::NodeType::Null:
      case YAML::NodeType::Undefined:
        n->kind = TreeNode::Kind::kScalar;
        break;
    }
    return n;
  }
};

// Deep merge: later values win key by key; an object whose type changes is replaced whole.
void merge_into(TreeNode* dst, std::unique_ptr<TreeNode> src) {
  if (dst->kind == TreeNode::Kind::kMap && src->kind == TreeNode::Kind::kMap) {
    TreeNode* dt = dst->find_child("type");
    TreeNode* st = src->find_child("type");
    if (dt && st && dt->text != st->text) {
      dst->children.clear();
    }
    for (auto& child : src->children) {
      TreeNode* existing = dst->find_child(child->name);
      if (existing) {
        merge_into(existing, std::move(child));
      } else {
        dst->add_child(std::move(child));
      }
    }
    return;
  }
  dst->kind = src->kind;
  dst->text = src->text;
  dst->loc = src->loc;
  dst->key_loc = src->key_loc;
  dst->children.clear();
  for (auto& child : src->children) dst->add_child(std::move(child));
}

std::string describe_node(const TreeNode* n) {
  if (n->object) return "object '" + n->path() + "' of type " + n->object->type_name();
  if (n->kind == TreeNode::Kind::kMap) return "section '" + n->path() + "'";
  return "value '" + value_to_string(n->value) + "' of '" + n->path() + "'";
}

}  // namespace

// --- Instantiation ---------------------------------------------------------------------------

struct Instantiator {
  ConfigTree& tree;
  TreeNode* root;
  // Provided values by their declared type ("vector.action_min"), in the order they appeared.
  std::vector<TreeNode*> provided;

  Instantiator(ConfigTree& t, TreeNode* r) : tree(t), root(r) {}

  void run() {
    for (auto& child : root->children) build(child.get(), nullptr);
  }

  [[noreturn]] void fail(const TreeNode* n, const std::string& message,
                         const std::string& hint = "") {
    throw ConfigError(message, n->path(), n->loc, hint);
  }

  // A problem with the key itself (e.g. an unknown parameter name): points at the key.
  [[noreturn]] void fail_key(const TreeNode* n, const std::string& message,
                             const std::string& hint = "") {
    throw ConfigError(message, n->path(), n->key_loc.known() ? n->key_loc : n->loc, hint);
  }

  void warn(const TreeNode* n, const std::string& message, bool at_key = false) {
    const SourceLocation& loc = at_key && n->key_loc.known() ? n->key_loc : n->loc;
    std::string w = loc.known() ? loc.str() + ": " : "";
    w += n->path() + ": " + message;
    tree.warnings_.push_back(w);
    log::warning("", w.substr(0));
  }

  // Every node is built once; references to nodes under construction are cycles.
  void build(TreeNode* n, const ParamSpec* spec) {
    if (n->state == TreeNode::State::kDone) return;
    if (n->state == TreeNode::State::kBuilding) fail(n, "circular definition");
    n->state = TreeNode::State::kBuilding;
    n->spec = spec;
    switch (n->kind) {
      case TreeNode::Kind::kMap:
        if (n->is_object_definition()) {
          build_object(n, spec);
        } else {
          build_section(n, spec);
        }
        break;
      case TreeNode::Kind::kList:
        build_list(n, spec);
        break;
      case TreeNode::Kind::kScalar:
        build_scalar(n, spec);
        break;
    }
    n->state = TreeNode::State::kDone;
  }

  void build_section(TreeNode* n, const ParamSpec* spec) {
    if (spec != nullptr) {
      if (spec->is_object()) {
        fail(n, "expected an object of type " + spec->base +
                    " (a map with a 'type:' key), found a map without 'type'");
      }
      fail(n, std::string("expected ") + article(spec) + ", found a map");
    }
    for (auto& child : n->children) build(child.get(), nullptr);
  }

  static std::string article(const ParamSpec* spec) {
    switch (spec->kind) {
      case ParamKind::kInt: return "an integer";
      case ParamKind::kDouble: return "a number";
      case ParamKind::kVector: return "a vector";
      case ParamKind::kString: return "a string";
      case ParamKind::kObject: return "an object of type " + spec->base;
      case ParamKind::kObjectList: return "a list of objects of type " + spec->base;
    }
    return "a value";
  }

  void build_list(TreeNode* n, const ParamSpec* spec) {
    if (spec == nullptr) {
      // A section value: a numeric list is a vector, anything else a list of values/objects.
      bool numeric = !n->children.empty();
      for (auto& c : n->children)
        numeric = numeric && c->kind == TreeNode::Kind::kScalar && yaml_looks_numeric(c->text);
      if (numeric) {
        n->value = list_to_vector(n, nullptr);
        return;
      }
      ObjectList objects;
      for (auto& c : n->children) {
        build(c.get(), nullptr);
        if (c->object) objects.push_back(c->object);
      }
      if (objects.size() == n->children.size() && !objects.empty()) n->value = objects;
      return;
    }
    switch (spec->kind) {
      case ParamKind::kObjectList: {
        ParamSpec element = *spec;
        element.kind = ParamKind::kObject;
        element.optional = false;
        ObjectList objects;
        for (auto& c : n->children) {
          build(c.get(), &element);
          c->spec = nullptr;  // `element` is a temporary
          objects.push_back(c->object);
        }
        n->value = objects;
        return;
      }
      case ParamKind::kVector:
        n->value = list_to_vector(n, spec);
        check_vector_range(n, spec, std::get<Vector>(n->value));
        return;
      case ParamKind::kObject:
        fail(n, "expected a single object of type " + spec->base + ", found a list");
      default:
        fail(n, std::string("expected ") + article(spec) + ", found a list");
    }
  }

  // A YAML sequence given for a vector: its elements are evaluated as one "[a, b, c]" expression
  // at the parameter node, so relative references mean the same as in a scalar value.
  Vector list_to_vector(TreeNode* n, const ParamSpec* spec) {
    std::vector<std::string> items;
    for (auto& c : n->children) {
      if (c->kind != TreeNode::Kind::kScalar) {
        fail(c.get(), std::string("expected a number, found a ") +
                          (c->kind == TreeNode::Kind::kMap ? "map" : "list"));
      }
      if (text::trim(c->text).empty()) fail(c.get(), "expected a number, found an empty value");
      items.push_back(c->text);
      c->state = TreeNode::State::kDone;
    }
    const Numeric v = numeric(n, "[" + text::join(items, ", ") + "]", "a vector of numbers");
    for (size_t i = 0; i < n->children.size() && i < static_cast<size_t>(v.v.size()); ++i)
      n->children[i]->value = v.v[static_cast<Eigen::Index>(i)];
    return v.v;
  }

  void build_scalar(TreeNode* n, const ParamSpec* spec) {
    const std::string text = text::trim(n->text);
    if (spec == nullptr) {
      build_loose_scalar(n, text);
      return;
    }
    switch (spec->kind) {
      case ParamKind::kObject:
      case ParamKind::kObjectList: {
        if (text.empty() || text == "0" || text == "none" || text == "~") {
          if (!spec->optional) {
            fail(n, "expected " + article(spec) + " (" + spec->description + "), found '" + text +
                        "'; this parameter is required");
          }
          n->value = spec->kind == ParamKind::kObject ? Value(std::monostate()) : Value(ObjectList());
          return;
        }
        TreeNode* target = reference(n, text, spec);
        if (spec->kind == ParamKind::kObjectList) {
          if (target->kind == TreeNode::Kind::kList) {
            const ObjectList* list = std::get_if<ObjectList>(&target->value);
            if (list == nullptr) fail(n, "expected a list of objects, found " + describe_node(target));
            for (Configurable* c : *list) check_type(n, c, spec);
            n->target = target;
            n->value = *list;
            return;
          }
          fail(n, "expected a list of objects of type " + spec->base + ", found " +
                      describe_node(target) + "; write it as a YAML list");
        }
        if (target->object == nullptr) {
          fail(n, "expected an object of type " + spec->type_string() + ", found " +
                      describe_node(target));
        }
        check_type(n, target->object, spec);
        n->object = target->object;
        n->target = const_cast<TreeNode*>(target->traversal());
        n->value = target->object;
        return;
      }
      case ParamKind::kString: {
        if (text::starts_with(text, "@")) {
          n->value = text;
        } else if (TreeNode* t = lookup(n, text); t && !text.empty() && t != n &&
                                                    t->kind == TreeNode::Kind::kScalar) {
          ensure_built(n, t, text);
          n->value = std::holds_alternative<std::string>(t->value) ? t->value
                                                                   : Value(value_to_string(t->value));
        } else {
          n->value = n->text;
        }
        const std::string s = std::get<std::string>(n->value);
        if (!spec->options.empty() &&
            std::find(spec->options.begin(), spec->options.end(), s) == spec->options.end()) {
          fail(n, "expected one of {" + text::join(spec->options, ", ") + "}, found '" + s + "'",
               text::did_you_mean(s, spec->options));
        }
        if (!spec->optional && s.empty()) fail(n, "required string parameter is empty");
        return;
      }
      case ParamKind::kInt:
      case ParamKind::kDouble:
      case ParamKind::kVector: {
        if (text.empty()) {
          n->value = spec->default_value;
          return;
        }
        if (text::starts_with(text, "@"))
          fail(n, std::string("expected ") + article(spec) + ", found verbatim text '" + text + "'");
        const Numeric v = numeric(n, text, article(spec));
        n->value = convert_numeric(n, spec, v);
        return;
      }
    }
  }

  Value convert_numeric(TreeNode* n, const ParamSpec* spec, const Numeric& v) {
    const std::string range = "[" + text::format_double(spec->min) + ", " +
                              text::format_double(spec->max) + "]";
    if (spec->kind == ParamKind::kVector) {
      check_vector_range(n, spec, v.v);
      return v.v;
    }
    if (v.v.size() != 1) {
      fail(n, std::string("expected ") + article(spec) + ", found the vector " +
                  text::format_vector(v.v));
    }
    const double d = v.v[0];
    if (std::isnan(d)) fail(n, std::string("expected ") + article(spec) + ", found NaN");
    if (spec->kind == ParamKind::kInt) {
      if (d != std::floor(d) || std::fabs(d) > 9.0e15) {
        fail(n, "expected an integer, found " + text::format_double(d));
      }
      if (d < spec->min || d > spec->max) {
        fail(n, "expected an integer in " + range + ", found " + text::format_double(d));
      }
      return static_cast<int64_t>(d);
    }
    if (d < spec->min || d > spec->max) {
      fail(n, "expected a number in " + range + ", found " + text::format_double(d));
    }
    return d;
  }

  void check_vector_range(TreeNode* n, const ParamSpec* spec, const Vector& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (std::isnan(v[i])) fail(n, "expected a vector of numbers, found NaN at element " + std::to_string(i));
      if (v[i] < spec->min || v[i] > spec->max) {
        fail(n, "expected vector elements in [" + text::format_double(spec->min) + ", " +
                    text::format_double(spec->max) + "], found " + text::format_double(v[i]) +
                    " at element " + std::to_string(i));
      }
    }
  }

  // A value in a plain section (e.g. a top-level variable): an object reference, a number or
  // vector, or text.
  void build_loose_scalar(TreeNode* n, const std::string& text) {
    if (text.empty()) return;
    if (text::starts_with(text, "@")) {
      n->value = text;
      return;
    }
    if (TreeNode* t = lookup(n, text); t && t != n) {
      ensure_built(n, t, text);
      if (t->object) {
        n->object = t->object;
        n->target = const_cast<TreeNode*>(t->traversal());
      }
      n->value = t->value;
      return;
    }
    ExpressionResult r;
    try {
      r = evaluate_expression(
          text, [&](const std::string& id) { return resolve_number(n, id, true, "a number"); });
    } catch (ConfigError& e) {
      throw e.with_path(n->path()).with_location(n->loc);
    }
    if (r.numeric()) {
      for (const auto& w : r.warnings) warn(n, w);
      n->value = r.value.scalar ? Value(r.value.v[0]) : Value(r.value.v);
    } else {
      n->value = n->text;
    }
  }

  Numeric numeric(TreeNode* n, const std::string& text, const std::string& expected) {
    ExpressionResult r;
    try {
      r = evaluate_expression(
          text, [&](const std::string& id) { return resolve_number(n, id, false, expected); });
    } catch (ConfigError& e) {
      throw e.with_path(n->path()).with_location(n->loc);
    }
    if (!r.numeric()) {
      std::string message = "expected " + expected + ", found '" + text + "'";
      if (r.reason != text && !r.reason.empty()) message += " ('" + r.reason + "' is not a number)";
      fail(n, message);
    }
    for (const auto& w : r.warnings) warn(n, w);
    return r.value;
  }

  // Resolves an identifier inside an expression. `loose` (section values): unknown names are
  // not errors, the value just stays text.
  std::optional<Numeric> resolve_number(TreeNode* n, const std::string& id, bool loose,
                                        const std::string& expected) {
    TreeNode* t = lookup(n, id);
    if (t == nullptr || t == n) {
      if (!loose && id.find('/') != std::string::npos) {
        throw ConfigError("reference '" + id + "' resolves to nothing", n->path(), n->loc,
                          path_hint(n, id));
      }
      return std::nullopt;
    }
    ensure_built(n, t, id);
    if (t->object) {
      if (loose) return std::nullopt;
      throw ConfigError(
          "expected " + expected + ", found '" + id + "', which is " + describe_node(t), n->path(),
          n->loc);
    }
    if (auto* i = std::get_if<int64_t>(&t->value)) return Numeric::of(static_cast<double>(*i));
    if (auto* d = std::get_if<double>(&t->value)) return Numeric::of(*d);
    if (auto* v = std::get_if<Vector>(&t->value)) return Numeric::of(*v);
    if (loose) return std::nullopt;
    throw ConfigError(
        "expected " + expected + ", found '" + id + "', which is " + describe_node(t), n->path(),
        n->loc);
  }

  // A referenced node must have been built before the referring one (document order), except
  // plain section values, which are evaluated on demand.
  void ensure_built(TreeNode* from, TreeNode* t, const std::string& path) {
    if (t->state == TreeNode::State::kDone) return;
    if (t->state == TreeNode::State::kBuilding) {
      fail(from, "reference '" + path + "' points to '" + t->path() +
                     "', which contains this parameter (a cycle)");
    }
    bool plain = t->kind == TreeNode::Kind::kScalar;
    if (t->kind == TreeNode::Kind::kList) {
      plain = true;
      for (const auto& c : t->children) plain = plain && c->kind == TreeNode::Kind::kScalar;
    }
    const bool in_section = plain && t->parent && !t->parent->is_object_definition();
    if (in_section) {
      build(t, nullptr);
      return;
    }
    // A plain parameter of an object that is being built (the referring object itself or one of
    // its owners) is evaluated on demand: its declaration is already known.
    TreeNode* owner = t->parent;
    if (plain && owner && owner->state == TreeNode::State::kBuilding && owner->type != nullptr) {
      const ParamSpec* ps = owner->request.find(t->name);
      if (ps && !ps->is_object() && !ps->provided()) {
        build(t, ps);
        return;
      }
    }
    fail(from, "reference '" + path + "' points to '" + t->path() + "', which is defined later" +
                   (t->loc.line ? " (line " + std::to_string(t->loc.line) + ")" : "") +
                   "; references can only point to what is defined before them");
  }

  TreeNode* reference(TreeNode* n, const std::string& path, const ParamSpec* spec) {
    TreeNode* t = lookup(n, path);
    if ((t == nullptr || t == n) && text::ends_with(path, ".yaml")) {
      // Meant as an include (relative to the file the value is in), but there is no such file.
      fs::path file(path);
      if (file.is_relative() && fs::path(n->loc.file).has_parent_path())
        file = fs::path(n->loc.file).parent_path() / file;
      fail(n, "expected an object of type " + spec->type_string() + ", found '" + path +
                  "', which is not an existing file ('" + file.string() + "')",
           file_hint(file.string()));
    }
    if (t == nullptr || t == n) {
      fail(n, "expected an object of type " + spec->type_string() + ", found '" + path +
                  "', which is neither a known path nor an object",
           path_hint(n, path));
    }
    ensure_built(n, t, path);
    return t;
  }

  void check_type(TreeNode* n, Configurable* c, const ParamSpec* spec) {
    if (c == nullptr) return;
    if (!c->type().is_a(spec->base)) {
      fail(n, "expected an object of type " + spec->type_string() + ", found '" + c->path() +
                  "' of type " + c->type_name());
    }
  }

  // Path resolution (config facts 1.5): relative to the parameter node (".." is its owner),
  // then absolute from the root. References are followed while walking.
  static TreeNode* walk(TreeNode* start, const std::string& path) {
    TreeNode* cur = start;
    for (const std::string& seg : text::split(path, '/')) {
      if (seg.empty() || seg == ".") continue;
      if (seg == "..") {
        cur = cur->parent;
        if (cur == nullptr) return nullptr;
        continue;
      }
      const TreeNode* base = cur->traversal();
      cur = base->find_child(seg);
      if (cur == nullptr) return nullptr;
    }
    return cur;
  }

  TreeNode* lookup(TreeNode* from, const std::string& path) const {
    if (path.empty() || path.find_first_of(" \t[]+,*()") != std::string::npos) return nullptr;
    if (path[0] == '/') return walk(root, rebased(path.substr(1)));
    if (TreeNode* t = walk(from, path); t && t != from && t != root) return t;
    if (text::starts_with(path, "..")) return nullptr;
    TreeNode* t = walk(root, rebased(path));
    return t == root ? nullptr : t;
  }

  // An absolute path after the tree's relocations (ConfigTree::relocated).
  std::string rebased(std::string path) const {
    for (const auto& [from, to] : tree.options_.rebase) {
      if (path == from) {
        path = to;
      } else if (text::starts_with(path, from + "/")) {
        path = to + path.substr(from.size());
      }
    }
    return path;
  }

  // "did you mean 'experiment/environment/task/action_max'?" for a path that resolves to nothing.
  std::string path_hint(TreeNode* from, const std::string& path) const {
    const std::vector<std::string> segs = text::split(path[0] == '/' ? path.substr(1) : path, '/');
    for (TreeNode* start : {from, root}) {
      TreeNode* cur = start;
      std::vector<std::string> fixed;
      bool ok = true;
      for (size_t i = 0; i < segs.size() && ok; ++i) {
        const std::string& seg = segs[i];
        if (seg == "..") {
          cur = cur->parent;
          ok = cur != nullptr;
          fixed.push_back(seg);
          continue;
        }
        const TreeNode* base = cur->traversal();
        TreeNode* next = base->find_child(seg);
        if (next == nullptr) {
          std::vector<std::string> names;
          for (const auto& c : base->children) names.push_back(c->name);
          const std::string best = text::closest(seg, names);
          if (best.empty() || base->children.empty()) {
            ok = false;
            break;
          }
          next = base->find_child(best);
          fixed.push_back(best);
        } else {
          fixed.push_back(seg);
        }
        cur = next;
      }
      if (ok && start == root && from != root) {
        const std::string suggestion = text::join(fixed, "/");
        if (suggestion != path) return "did you mean '" + suggestion + "'?";
      }
      if (ok && start == from && segs[0] == "..") {
        const std::string suggestion = text::join(fixed, "/");
        if (suggestion != path) return "did you mean '" + suggestion + "'?";
      }
    }
    return "";
  }

  void build_object(TreeNode* n, const ParamSpec* spec) {
    TreeNode* type_node = n->find_child("type");
    type_node->state = TreeNode::State::kDone;
    const std::string type_name = text::trim(type_node->text);
    const TypeInfo* info = nullptr;
    try {
      info = &Registry::instance().resolve(type_name, spec ? spec->base : "");
    } catch (ConfigError& e) {
      throw e.with_path(n->path()).with_location(type_node->loc);
    }
    if (spec != nullptr && spec->kind == ParamKind::kObjectList) {
      fail(n, "expected a list of objects of type " + spec->base +
                  ", found a single object; write it as a list ('- type: " + info->name + "')");
    }
    if (spec != nullptr && !info->is_a(spec->base)) {
      std::vector<std::string> candidates;
      for (const TypeInfo* t : Registry::instance().types_with_prefix(spec->base))
        candidates.push_back(t->name);
      fail(type_node, "expected a type starting with '" + spec->base + "' (" +
                          spec->description + "), found '" + info->name + "'",
           text::did_you_mean(type_name, candidates));
    }
    const std::string role = spec ? spec->role : "";
    n->type = info;
    n->request = info->request(role);
    const std::string path = n->path();

    for (auto& child : n->children) {
      TreeNode* c = child.get();
      if (c == type_node) continue;
      const ParamSpec* ps = n->request.find(c->name);
      if (ps == nullptr) {
        const std::vector<std::string> names = n->request.names();
        std::string message = "unknown parameter '" + c->name + "' for " + info->name;
        message += names.empty() ? " (it has no parameters)"
                                 : "; expected one of: " + text::join(names, ", ");
        const std::string hint = text::did_you_mean(c->name, names);
        if (tree.options_.lenient) {
          warn(c, message + (hint.empty() ? "" : " (" + hint + ")") + "; ignored (--lenient)",
               true);
          c->ignored = true;
          build(c, nullptr);
          continue;
        }
        fail_key(c, message, hint);
      }
      if (ps->provided()) {
        fail_key(c, "'" + c->name + "' is provided by " + info->name +
                        " and cannot be set in the configuration; expected one of: " +
                        text::join(n->request.names(), ", "));
      }
      build(c, ps);
    }

    // Missing parameters: system values, defaults, or an error for required objects.
    for (const ParamSpec& ps : n->request) {
      if (ps.provided() || n->find_child(ps.name)) continue;
      auto d = std::make_unique<TreeNode>();
      d->name = ps.name;
      d->loc = n->loc;
      d->defaulted = true;
      TreeNode* node = n->add_child(std::move(d));
      node->spec = &ps;
      std::optional<Value> sys;
      if (ps.mutability == Mutability::kSystem && !ps.role.empty()) sys = system_value(node, ps);
      if (sys) {
        node->value = *sys;
        if (auto* c = std::get_if<Configurable*>(&*sys)) node->object = *c;
        node->kind = TreeNode::Kind::kScalar;
      } else if (ps.is_object()) {
        if (!ps.optional) {
          fail(n, "missing required parameter '" + ps.name + "': expected " + article(&ps) + " (" +
                      ps.description + "), found nothing");
        }
        node->value = ps.kind == ParamKind::kObject ? Value(std::monostate()) : Value(ObjectList());
      } else {
        if (!ps.optional && ps.kind == ParamKind::kString &&
            std::get<std::string>(ps.default_value).empty()) {
          fail(n, "missing required parameter '" + ps.name + "': expected " + article(&ps) + " (" +
                      ps.description + "), found nothing");
        }
        node->value = ps.default_value;
      }
      node->state = TreeNode::State::kDone;
    }

    Configuration config;
    config.set_path(path);
    for (const ParamSpec& ps : n->request) {
      if (ps.provided()) continue;
      config.set(ps.name, n->find_child(ps.name)->value);
    }

    std::unique_ptr<Configurable> object = info->create();
    object->attach(info, path, role, tree.options_.seed);
    object->set_tree(&tree);
    object->set_configuration(std::move(config));
    try {
      object->configure(object->mutable_configuration());
    } catch (ConfigError& e) {
      throw e.with_path(path).with_location(n->loc);
    } catch (const NumericError& e) {
      throw ConfigError(e.what(), path, n->loc);
    } catch (const std::exception& e) {
      throw ConfigError(e.what(), path, n->loc);
    }

    // Publish provided values as children, so later parameters can refer to them.
    for (const ParamSpec& ps : n->request) {
      if (!ps.provided()) continue;
      const Value* v = object->configuration().find(ps.name);
      if (v == nullptr || std::holds_alternative<std::monostate>(*v)) continue;
      auto p = std::make_unique<TreeNode>();
      p->name = ps.name;
      p->loc = n->loc;
      p->provided = true;
      p->spec = &ps;
      p->value = *v;
      p->state = TreeNode::State::kDone;
      if (auto* c = std::get_if<Configurable*>(v)) {
        p->object = *c;
        p->kind = TreeNode::Kind::kMap;
      }
      provided.push_back(n->add_child(std::move(p)));
    }

    n->owned = std::move(object);
    n->object = n->owned.get();
    n->value = n->object;
  }

  // A system parameter left out takes the value provided under its role, when that value is
  // unambiguous (config facts, difference 9). Compound roles ("int.a+int.b") add or concatenate.
  std::optional<Value> system_value(TreeNode* node, const ParamSpec& ps) {
    const std::string full = ps.type_string();
    std::vector<std::string> parts = text::split(full, '+');
    std::optional<Value> total;
    for (size_t i = 0; i < parts.size(); ++i) {
      std::optional<Value> v = provided_value(node, ps, parts[i]);
      if (!v) return std::nullopt;
      if (!total) {
        total = v;
        continue;
      }
      if (auto* ai = std::get_if<int64_t>(&*total); ai && std::holds_alternative<int64_t>(*v)) {
        total = *ai + std::get<int64_t>(*v);
      } else {
        Configuration tmp;
        tmp.set("a", *total);
        tmp.set("b", *v);
        const Vector a = tmp.get<Vector>("a"), b = tmp.get<Vector>("b");
        Vector r(a.size() + b.size());
        r << a, b;
        total = r;
      }
    }
    return total;
  }

  std::optional<Value> provided_value(TreeNode* node, const ParamSpec& ps, const std::string& type) {
    const size_t dot = type.find('.');
    const std::string base = type.substr(0, dot);
    const std::string role = dot == std::string::npos ? "" : type.substr(dot + 1);
    std::vector<TreeNode*> matches;
    for (TreeNode* p : provided) {
      const ParamSpec* s = p->spec;
      if (s->base.rfind(base, 0) != 0 && base != s->base) continue;
      if (!text::starts_with(s->role, role)) continue;
      matches.push_back(p);
    }
    if (matches.empty()) return std::nullopt;
    const std::string first = value_to_string(matches.front()->value);
    std::vector<std::string> differing;
    for (TreeNode* m : matches) {
      if (value_to_string(m->value) != first) differing.push_back(m->path());
    }
    if (!differing.empty()) {
      std::vector<std::string> listed;
      for (TreeNode* m : matches) listed.push_back(m->path() + " = " + value_to_string(m->value));
      fail(node->parent, "system parameter '" + ps.name + "' (" + ps.type_string() +
                             ") is ambiguous: several objects provide it (" +
                             text::join(listed, "; ") + "); set it explicitly");
    }
    Value v = matches.front()->value;
    // Integers provided as int, requested as int: keep the kind of the request.
    if (ps.kind == ParamKind::kDouble) {
      Configuration tmp;
      tmp.set("v", v);
      return Value(tmp.get<double>("v"));
    }
    if (ps.kind == ParamKind::kVector && !std::holds_alternative<Vector>(v)) {
      Configuration tmp;
      tmp.set("v", v);
      return Value(tmp.get<Vector>("v"));
    }
    return v;
  }
};

// --- YAML output -----------------------------------------------------------------------------

namespace {

void emit_value(YAML::Emitter& out, const TreeNode* n);

void emit_scalar_value(YAML::Emitter& out, const Value& v) {
  if (auto* i = std::get_if<int64_t>(&v)) {
    out << *i;
  } else if (auto* d = std::get_if<double>(&v)) {
    out << YAML::Value << text::format_double(*d);
  } else if (auto* x = std::get_if<Vector>(&v)) {
    out << YAML::Flow << YAML::BeginSeq;
    for (Eigen::Index i = 0; i < x->size(); ++i) out << text::format_double((*x)[i]);
    out << YAML::EndSeq;
  } else if (auto* s = std::get_if<std::string>(&v)) {
    out << *s;
  } else if (auto* c = std::get_if<Configurable*>(&v)) {
    out << (*c ? (*c)->path() : std::string("0"));
  } else if (auto* l = std::get_if<ObjectList>(&v)) {
    out << YAML::BeginSeq;
    for (Configurable* c : *l) out << (c ? c->path() : std::string("0"));
    out << YAML::EndSeq;
  } else {
    out << YAML::Null;
  }
}

void emit_object(YAML::Emitter& out, const TreeNode* n) {
  out << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << n->type->name;
  // Children in their order in the tree (as written, then the defaults filled in), so that the
  // dump loads again: a reference may only point to an object defined before it.
  for (const auto& child : n->children) {
    const TreeNode* c = child.get();
    auto ps = std::find_if(n->request.begin(), n->request.end(),
                           [&](const ParamSpec& p) { return p.name == c->name; });
    if (ps == n->request.end() || ps->provided()) continue;
    if (std::holds_alternative<std::monostate>(c->value)) continue;
    out << YAML::Key << ps->name << YAML::Value;
    emit_value(out, c);
  }
  out << YAML::EndMap;
}

void emit_value(YAML::Emitter& out, const TreeNode* n) {
  if (n->owned) {
    emit_object(out, n);
    return;
  }
  if (n->object && n->target) {
    out << n->target->path();  // a reference: written as the absolute path of its target
    return;
  }
  if (n->object) {
    out << n->object->path();
    return;
  }
  if (n->kind == TreeNode::Kind::kList && n->spec && n->spec->kind == ParamKind::kObjectList &&
      n->target == nullptr) {
    out << YAML::BeginSeq;
    for (const auto& c : n->children) emit_value(out, c.get());
    out << YAML::EndSeq;
    return;
  }
  if (n->kind == TreeNode::Kind::kMap) {
    out << YAML::BeginMap;
    for (const auto& c : n->children) {
      if (c->provided || c->ignored) continue;
      out << YAML::Key << c->name << YAML::Value;
      emit_value(out, c.get());
    }
    out << YAML::EndMap;
    return;
  }
  if (n->kind == TreeNode::Kind::kList && std::holds_alternative<std::monostate>(n->value)) {
    out << YAML::BeginSeq;
    for (const auto& c : n->children) emit_value(out, c.get());
    out << YAML::EndSeq;
    return;
  }
  if (n->state != TreeNode::State::kDone) {
    out << n->text;
    return;
  }
  emit_scalar_value(out, n->value);
}

void emit_source(YAML::Emitter& out, const TreeNode* n) {
  switch (n->kind) {
    case TreeNode::Kind::kMap:
      out << YAML::BeginMap;
      for (const auto& c : n->children) {
        if (c->provided || c->defaulted) continue;
        out << YAML::Key << c->name << YAML::Value;
        emit_source(out, c.get());
      }
      out << YAML::EndMap;
      break;
    case TreeNode::Kind::kList:
      out << YAML::BeginSeq;
      for (const auto& c : n->children) emit_source(out, c.get());
      out << YAML::EndSeq;
      break;
    case TreeNode::Kind::kScalar:
      out << n->text;
      break;
  }
}

}  // namespace

// --- ConfigTree ------------------------------------------------------------------------------

ConfigTree::ConfigTree() : ConfigTree(Options{}) {}

ConfigTree::ConfigTree(Options options) : options_(options), root_(std::make_unique<TreeNode>()) {
  root_->kind = TreeNode::Kind::kMap;
}

ConfigTree::~ConfigTree() {
  // Destroy objects in reverse order of construction: users of an object go before it.
  std::vector<TreeNode*> order;
  std::function<void(TreeNode*)> collect = [&](TreeNode* n) {
    for (auto& c : n->children) collect(c.get());
    if (n->owned) order.push_back(n);
  };
  if (root_) collect(root_.get());
  for (auto it = order.rbegin(); it != order.rend(); ++it) (*it)->owned.reset();
}

ConfigTree::ConfigTree(ConfigTree&&) noexcept = default;
ConfigTree& ConfigTree::operator=(ConfigTree&&) noexcept = default;

void ConfigTree::load_file(const std::string& filename) {
  GRL_CHECK(!instantiated_, "load after instantiate");
  Loader loader;
  auto node = loader.load_file(filename);
  if (node->kind != TreeNode::Kind::kMap) {
    throw ConfigError("the top level of a configuration must be a map (e.g. 'experiment: ...')",
                      "", node->loc);
  }
  merge_into(root_.get(), std::move(node));
}

void ConfigTree::load_string(const std::string& yaml, const std::string& name) {
  GRL_CHECK(!instantiated_, "load after instantiate");
  Loader loader;
  auto node = loader.parse(yaml, name);
  if (node->kind != TreeNode::Kind::kMap) {
    throw ConfigError("the top level of a configuration must be a map (e.g. 'experiment: ...')",
                      "", node->loc);
  }
  merge_into(root_.get(), std::move(node));
}

void ConfigTree::load_argument(const std::string& argument) {
  std::error_code ec;
  if (fs::is_regular_file(argument, ec)) {
    load_file(argument);
    return;
  }
  static const std::regex override_re(R"(^/?[A-Za-z_][A-Za-z0-9_./-]*=)");
  std::smatch m;
  if (std::regex_search(argument, m, override_re)) {
    const size_t eq = argument.find('=');
    override_value(argument.substr(0, eq), argument.substr(eq + 1));
    return;
  }
  if (argument.find(':') != std::string::npos || argument.find('{') != std::string::npos) {
    load_string(argument, "");
    return;
  }
  Loader loader;
  loader.load_file(argument);  // throws "does not exist" with a did-you-mean hint
}

void ConfigTree::override_value(const std::string& path, const std::string& yaml_value) {
  GRL_CHECK(!instantiated_, "override after instantiate");
  std::vector<std::string> segs = text::split(path[0] == '/' ? path.substr(1) : path, '/');
  if (segs.empty() || segs.back().empty()) {
    throw ConfigError("invalid override '" + path + "=" + yaml_value + "': no parameter name");
  }
  TreeNode* cur = root_.get();
  for (size_t i = 0; i + 1 < segs.size(); ++i) {
    TreeNode* next = cur->find_child(segs[i]);
    if (next == nullptr) {
      std::vector<std::string> names;
      for (const auto& c : cur->children) names.push_back(c->name);
      const std::string where = cur == root_.get() ? "the top level" : "'" + cur->path() + "'";
      throw ConfigError("override '" + path + "': " + where + " has no '" + segs[i] + "'",
                        "", {"command line", 0, 0}, text::did_you_mean(segs[i], names));
    }
    if (next->kind == TreeNode::Kind::kScalar) {
      throw ConfigError("override '" + path + "': '" + next->path() + "' is the value '" +
                            next->text + "', not an object; override the object it refers to",
                        "", {"command line", 0, 0});
    }
    cur = next;
  }
  Loader loader;
  const std::string where = path[0] == '/' ? path.substr(1) : path;
  std::unique_ptr<TreeNode> value;
  try {
    value = loader.parse(yaml_value.empty() ? "~" : yaml_value, "command line", where);
  } catch (const ConfigError& e) {
    if (e.location().file != "command line") throw;  // e.g. an error in an included file
    // Not YAML (e.g. "[1, 2] * 3" or "@text"): the text itself is the value.
    value = std::make_unique<TreeNode>();
    value->kind = TreeNode::Kind::kScalar;
    value->text = substitute_environment(yaml_value, ".");
  }
  value->name = segs.back();
  value->loc = {"command line", 0, 0};
  value->key_loc = value->loc;
  if (TreeNode* existing = cur->find_child(segs.back())) {
    merge_into(existing, std::move(value));
  } else {
    cur->add_child(std::move(value));
  }
}

void ConfigTree::instantiate() {
  GRL_CHECK(!instantiated_, "instantiate twice");
  if (!options_.seed_given) {
    if (TreeNode* s = root_->find_child("seed"); s && s->kind == TreeNode::Kind::kScalar) {
      double d;
      if (!text::parse_double(text::trim(s->text), &d) || d < 0 || d != std::floor(d)) {
        throw ConfigError("expected a non-negative integer seed, found '" + s->text + "'", "seed",
                          s->loc);
      }
      options_.seed = static_cast<uint64_t>(d);
    }
  }
  Instantiator inst(*this, root_.get());
  inst.run();
  instantiated_ = true;
}

Configurable* ConfigTree::find(const std::string& path) const {
  TreeNode* n = Instantiator::walk(root_.get(), path[0] == '/' ? path.substr(1) : path);
  return n ? n->object : nullptr;
}

const Value* ConfigTree::value(const std::string& path) const {
  TreeNode* n = Instantiator::walk(root_.get(), path[0] == '/' ? path.substr(1) : path);
  return n && n != root_.get() ? &n->value : nullptr;
}

bool ConfigTree::has(const std::string& path) const {
  TreeNode* n = Instantiator::walk(root_.get(), path[0] == '/' ? path.substr(1) : path);
  return n != nullptr && n != root_.get();
}

std::vector<std::string> ConfigTree::top_level_keys() const {
  std::vector<std::string> keys;
  for (const auto& c : root_->children) keys.push_back(c->name);
  return keys;
}

std::string ConfigTree::dump() const {
  YAML::Emitter out;
  out << YAML::BeginMap;
  if (!root_->find_child("seed")) out << YAML::Key << "seed" << YAML::Value << options_.seed;
  for (const auto& c : root_->children) {
    if (c->ignored) continue;
    out << YAML::Key << c->name << YAML::Value;
    if (c->name == "seed" && !instantiated_) {
      out << c->text;
      continue;
    }
    if (c->name == "seed") {
      out << options_.seed;
      continue;
    }
    emit_value(out, c.get());
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::unique_ptr<ConfigTree> ConfigTree::relocated(const std::string& from, const std::string& to,
                                                  Options options) const {
  auto strip = [](const std::string& p) { return p.size() && p[0] == '/' ? p.substr(1) : p; };
  const std::string f = strip(from), t = strip(to);
  auto copy = std::make_unique<ConfigTree>(options);
  copy->root_ = root_->clone_source();
  // Plain child lookup: the moved node must be a definition, not a reference.
  auto find = [&](const std::string& path) {
    TreeNode* n = copy->root_.get();
    for (const std::string& seg : text::split(path, '/')) {
      n = n ? n->find_child(seg) : nullptr;
    }
    return n;
  };
  TreeNode* source = find(f);
  TreeNode* target = find(t);
  if (source == nullptr || target == nullptr || target->parent == nullptr || f.empty() || t.empty()) {
    throw ConfigError("cannot move '" + f + "' to '" + t + "': no such definition");
  }
  if (text::starts_with(t + "/", f + "/")) {
    throw ConfigError("cannot move '" + f + "' into itself ('" + t + "')");
  }
  auto detach = [](TreeNode* n) {
    auto& siblings = n->parent->children;
    for (auto it = siblings.begin(); it != siblings.end(); ++it) {
      if (it->get() == n) {
        std::unique_ptr<TreeNode> owned = std::move(*it);
        siblings.erase(it);
        return owned;
      }
    }
    return std::unique_ptr<TreeNode>();
  };
  std::unique_ptr<TreeNode> moved = detach(source);
  TreeNode* parent = target->parent;
  for (auto& slot : parent->children) {
    if (slot.get() == target) {
      moved->name = slot->name;
      moved->parent = parent;
      slot = std::move(moved);
      break;
    }
  }
  copy->options_.rebase.emplace_back(f, t);
  return copy;
}

std::string ConfigTree::source() const {
  YAML::Emitter out;
  emit_source(out, root_.get());
  return std::string(out.c_str()) + "\n";
}

}  // namespace grl
