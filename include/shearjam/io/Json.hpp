#pragma once
// A minimal JSON value, enough to write summaries and checkpoints and to read back what dump()
// wrote (analyse, --resume). Objects keep insertion order so outputs are stable and diffable.
#include <concepts>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace shearjam::io {

class JsonValue {
 public:
  enum class Kind { Null, Boolean, Number, String, Array, Object };

  JsonValue() = default;  // null
  JsonValue(std::nullptr_t) {}
  JsonValue(bool value) : kind_(Kind::Boolean), boolean_(value) {}
  template <class T>
    requires(std::integral<T> || std::floating_point<T>) && (!std::same_as<T, bool>)
  JsonValue(T value) : kind_(Kind::Number), number_(static_cast<double>(value)) {}
  JsonValue(const char* value) : kind_(Kind::String), string_(value) {}
  JsonValue(std::string_view value) : kind_(Kind::String), string_(value) {}
  JsonValue(std::string value) : kind_(Kind::String), string_(std::move(value)) {}

  static JsonValue array();
  static JsonValue object();

  Kind kind() const { return kind_; }
  bool isNull() const { return kind_ == Kind::Null; }
  bool isBoolean() const { return kind_ == Kind::Boolean; }
  bool isNumber() const { return kind_ == Kind::Number; }
  bool isString() const { return kind_ == Kind::String; }
  bool isArray() const { return kind_ == Kind::Array; }
  bool isObject() const { return kind_ == Kind::Object; }

  // Reading. A value of another kind, a missing key or an index out of range is bad input
  // (shearjam::InputError), since these are used on files read back from disk.
  bool asBoolean() const;
  double asNumber() const;
  const std::string& asString() const;
  std::size_t size() const;                              // array or object
  const JsonValue& operator[](std::size_t index) const;  // array element or object member value
  const std::string& keyAt(std::size_t index) const;     // object member name
  const JsonValue* find(std::string_view key) const;     // object; nullptr when absent
  const JsonValue& at(std::string_view key) const;       // object

  // Building (std::logic_error on a value of the wrong kind).
  JsonValue& append(JsonValue value);                   // array; returns the new element
  JsonValue& set(std::string_view key, JsonValue value);  // object; replaces an existing key in place

  // indent < 0: one line; indent >= 0: one member per line, nested by `indent` spaces. Numbers
  // are printed with 17 significant digits (exact round trip); NaN and infinities become null.
  std::string dump(int indent = -1) const;

  friend bool operator==(const JsonValue& a, const JsonValue& b);

 private:
  void dumpTo(std::string& out, int indent, int depth) const;

  Kind kind_ = Kind::Null;
  bool boolean_ = false;
  double number_ = 0;
  std::string string_;
  std::vector<JsonValue> items_;   // array elements, or object member values
  std::vector<std::string> keys_;  // object member names, parallel to items_
};

// Parses one JSON text (RFC 8259; surrounding blanks allowed). Errors are shearjam::InputError
// naming `sourceName`, the line and the column.
JsonValue parseJson(std::string_view text, std::string_view sourceName = "JSON");

}  // namespace shearjam::io
