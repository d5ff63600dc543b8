#include "shearjam/io/Json.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "shearjam/core/Errors.hpp"
#include "shearjam/io/NumberText.hpp"

namespace shearjam::io {

namespace {

const char* kindName(JsonValue::Kind kind) {
  switch (kind) {
    case JsonValue::Kind::Null: return "null";
    case JsonValue::Kind::Boolean: return "a boolean";
    case JsonValue::Kind::Number: return "a number";
    case JsonValue::Kind::String: return "a string";
    case JsonValue::Kind::Array: return "an array";
    case JsonValue::Kind::Object: return "an object";
  }
  return "a value";
}

void appendEscaped(std::string& out, const std::string& text) {
  out += '"';
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escape[8];
          std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += escape;
        } else {
          out += c;  // UTF-8 passes through unchanged
        }
    }
  }
  out += '"';
}

void newline(std::string& out, int indent, int depth) {
  if (indent < 0) return;
  out += '\n';
  out.append(static_cast<std::size_t>(indent) * static_cast<std::size_t>(depth), ' ');
}

}  // namespace

JsonValue JsonValue::array() {
  JsonValue value;
  value.kind_ = Kind::Array;
  return value;
}

JsonValue JsonValue::object() {
  JsonValue value;
  value.kind_ = Kind::Object;
  return value;
}

bool JsonValue::asBoolean() const {
  if (kind_ != Kind::Boolean) throw InputError(std::string("JSON: expected a boolean, found ") + kindName(kind_));
  return boolean_;
}

double JsonValue::asNumber() const {
  if (kind_ != Kind::Number) throw InputError(std::string("JSON: expected a number, found ") + kindName(kind_));
  return number_;
}

const std::string& JsonValue::asString() const {
  if (kind_ != Kind::String) throw InputError(std::string("JSON: expected a string, found ") + kindName(kind_));
  return string_;
}

std::size_t JsonValue::size() const {
  if (kind_ != Kind::Array && kind_ != Kind::Object)
    throw InputError(std::string("JSON: expected an array or an object, found ") + kindName(kind_));
  return items_.size();
}

const JsonValue& JsonValue::operator[](std::size_t index) const {
  if (index >= size())
    throw InputError("JSON: index " + std::to_string(index) + " out of range (size " + std::to_string(size()) + ")");
  return items_[index];
}

const std::string& JsonValue::keyAt(std::size_t index) const {
  if (kind_ != Kind::Object) throw InputError(std::string("JSON: expected an object, found ") + kindName(kind_));
  if (index >= keys_.size()) throw InputError("JSON: member " + std::to_string(index) + " out of range");
  return keys_[index];
}

const JsonValue* JsonValue::find(std::string_view key) const {
  if (kind_ != Kind::Object) throw InputError(std::string("JSON: expected an object, found ") + kindName(kind_));
  for (std::size_t i = 0; i < keys_.size(); ++i)
    if (keys_[i] == key) return &items_[i];
  return nullptr;
}

const JsonValue& JsonValue::at(std::string_view key) const {
  const JsonValue* value = find(key);
  if (!value) throw InputError("JSON: expected a member \"" + std::string(key) + "\"");
  return *value;
}

JsonValue& JsonValue::append(JsonValue value) {
  if (kind_ != Kind::Array) throw std::logic_error(std::string("JsonValue::append on ") + kindName(kind_));
  items_.push_back(std::move(value));
  return items_.back();
}

JsonValue& JsonValue::set(std::string_view key, JsonValue value) {
  if (kind_ != Kind::Object) throw std::logic_error(std::string("JsonValue::set on ") + kindName(kind_));
  for (std::size_t i = 0; i < keys_.size(); ++i)
    if (keys_[i] == key) return items_[i] = std::move(value);
  keys_.emplace_back(key);
  items_.push_back(std::move(value));
  return items_.back();
}

std::string JsonValue::dump(int indent) const {
  std::string out;
  dumpTo(out, indent, 0);
  return out;
}

void JsonValue::dumpTo(std::string& out, int indent, int depth) const {
  switch (kind_) {
    case Kind::Null: out += "null"; return;
    case Kind::Boolean: out += boolean_ ? "true" : "false"; return;
    case Kind::Number: out += std::isfinite(number_) ? formatReal(number_, 17) : "null"; return;
    case Kind::String: appendEscaped(out, string_); return;
    case Kind::Array:
    case Kind::Object: {
      const bool isObject = kind_ == Kind::Object;
      out += isObject ? '{' : '[';
      for (std::size_t i = 0; i < items_.size(); ++i) {
        if (i > 0) out += ',';
        newline(out, indent, depth + 1);
        if (isObject) {
          appendEscaped(out, keys_[i]);
          out += indent < 0 ? ":" : ": ";
        }
        items_[i].dumpTo(out, indent, depth + 1);
      }
      if (!items_.empty()) newline(out, indent, depth);
      out += isObject ? '}' : ']';
      return;
    }
  }
}

bool operator==(const JsonValue& a, const JsonValue& b) {
  if (a.kind_ != b.kind_) return false;
  switch (a.kind_) {
    case JsonValue::Kind::Null: return true;
    case JsonValue::Kind::Boolean: return a.boolean_ == b.boolean_;
    case JsonValue::Kind::Number: return a.number_ == b.number_;
    case JsonValue::Kind::String: return a.string_ == b.string_;
    case JsonValue::Kind::Array:
    case JsonValue::Kind::Object: return a.keys_ == b.keys_ && a.items_ == b.items_;
  }
  return false;
}

}  // namespace shearjam::io
