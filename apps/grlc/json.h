// A small JSON value for grlc's HTTP API: null, booleans, numbers, strings, arrays and objects
// whose keys keep their insertion order (configuration trees are ordered: references may only
// point to what is defined before them).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace grlc {

class Json {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  using Members = std::vector<std::pair<std::string, Json>>;

  Json() = default;
  Json(std::nullptr_t) {}                                                     // NOLINT
  Json(bool b) : type_(Type::kBool), bool_(b) {}                              // NOLINT
  Json(double d) : type_(Type::kNumber), number_(d) {}                        // NOLINT
  Json(int i) : type_(Type::kNumber), number_(i) {}                           // NOLINT
  Json(int64_t i) : type_(Type::kNumber), number_(static_cast<double>(i)) {}  // NOLINT
  Json(size_t i) : type_(Type::kNumber), number_(static_cast<double>(i)) {}   // NOLINT
  Json(std::string s) : type_(Type::kString), string_(std::move(s)) {}        // NOLINT
  Json(const char* s) : type_(Type::kString), string_(s) {}                   // NOLINT

  static Json array() {
    Json j;
    j.type_ = Type::kArray;
    return j;
  }
  static Json object() {
    Json j;
    j.type_ = Type::kObject;
    return j;
  }
  // Parses JSON text; throws std::runtime_error with the offset of the problem.
  static Json parse(const std::string& text);

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::kNull; }
  bool is_bool() const { return type_ == Type::kBool; }
  bool is_number() const { return type_ == Type::kNumber; }
  bool is_string() const { return type_ == Type::kString; }
  bool is_array() const { return type_ == Type::kArray; }
  bool is_object() const { return type_ == Type::kObject; }

  bool as_bool() const { return bool_; }
  double as_number() const { return number_; }
  const std::string& as_string() const { return string_; }
  // String value, or `fallback` for anything else.
  std::string str(const std::string& fallback = "") const {
    return type_ == Type::kString ? string_ : fallback;
  }

  // Arrays.
  const std::vector<Json>& items() const { return items_; }
  std::vector<Json>& items() { return items_; }
  void push_back(Json j);
  size_t size() const { return type_ == Type::kArray ? items_.size() : members_.size(); }

  // Objects.
  const Members& members() const { return members_; }
  const Json* find(const std::string& key) const;
  Json* find(const std::string& key);
  bool has(const std::string& key) const { return find(key) != nullptr; }
  // The member `key`, created (null) if absent; turns a null value into an object.
  Json& operator[](const std::string& key);
  // The member `key`, or a null value.
  const Json& at(const std::string& key) const;
  void erase(const std::string& key);

  std::string dump() const;

 private:
  void dump_to(std::string* out) const;

  Type type_ = Type::kNull;
  bool bool_ = false;
  double number_ = 0;
  std::string string_;
  std::vector<Json> items_;
  Members members_;
};

std::string json_quote(const std::string& s);

}  // namespace grlc
