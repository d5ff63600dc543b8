// parseJson: a recursive-descent reader for RFC 8259 JSON.
#include <cstdint>
#include <string>

#include "shearjam/core/Errors.hpp"
#include "shearjam/io/Json.hpp"
#include "shearjam/io/NumberText.hpp"

namespace shearjam::io {

namespace {

class JsonReader {
 public:
  JsonReader(std::string_view text, std::string_view sourceName) : text_(text), sourceName_(sourceName) {}

  JsonValue document() {
    skipBlanks();
    JsonValue value = readValue(0);
    skipBlanks();
    if (position_ != text_.size()) fail("expected the end of the text");
    return value;
  }

 private:
  // Deep enough for any file we write, shallow enough that hostile input cannot exhaust the stack.
  static constexpr int kMaxDepth = 256;

  [[noreturn]] void fail(const std::string& expected) const {
    int line = 1, column = 1;
    for (std::size_t i = 0; i < position_ && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    const std::string found = position_ >= text_.size() ? "the end of the text"
                                                        : "'" + std::string(1, text_[position_]) + "'";
    throw InputError(std::string(sourceName_) + ": line " + std::to_string(line) + ", column " +
                     std::to_string(column) + ": " + expected + ", found " + found);
  }

  bool atEnd() const { return position_ >= text_.size(); }
  char peek() const { return atEnd() ? '\0' : text_[position_]; }

  void skipBlanks() {
    while (!atEnd() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r')) ++position_;
  }

  void expectWord(std::string_view word) {
    if (text_.substr(position_, word.size()) != word) fail("expected a JSON value");
    position_ += word.size();
  }

  JsonValue readValue(int depth) {
    if (depth > kMaxDepth) fail("expected at most " + std::to_string(kMaxDepth) + " levels of nesting");
    switch (peek()) {
      case '{': return readObject(depth);
      case '[': return readArray(depth);
      case '"': return JsonValue(readString());
      case 't': expectWord("true"); return JsonValue(true);
      case 'f': expectWord("false"); return JsonValue(false);
      case 'n': expectWord("null"); return JsonValue();
      default:
        if (peek() == '-' || (peek() >= '0' && peek() <= '9')) return JsonValue(readNumber());
        fail("expected a JSON value");
    }
  }

  JsonValue readObject(int depth) {
    JsonValue object = JsonValue::object();
    ++position_;  // '{'
    skipBlanks();
    if (peek() == '}') {
      ++position_;
      return object;
    }
    while (true) {
      skipBlanks();
      if (peek() != '"') fail("expected a member name in double quotes");
      std::string key = readString();
      skipBlanks();
      if (peek() != ':') fail("expected ':' after the member name");
      ++position_;
      skipBlanks();
      object.set(key, readValue(depth + 1));
      skipBlanks();
      if (peek() == ',') {
        ++position_;
      } else if (peek() == '}') {
        ++position_;
        return object;
      } else {
        fail("expected ',' or '}' in an object");
      }
    }
  }

  JsonValue readArray(int depth) {
    JsonValue array = JsonValue::array();
    ++position_;  // '['
    skipBlanks();
    if (peek() == ']') {
      ++position_;
      return array;
    }
    while (true) {
      skipBlanks();
      array.append(readValue(depth + 1));
      skipBlanks();
      if (peek() == ',') {
        ++position_;
      } else if (peek() == ']') {
        ++position_;
        return array;
      } else {
        fail("expected ',' or ']' in an array");
      }
    }
  }

  double readNumber() {
    // The JSON grammar is stricter than from_chars (no leading '+', zeros or bare '.'), so check it
    // first and let from_chars convert.
    const std::size_t start = position_;
    const auto digits = [this] {
      const std::size_t first = position_;
      while (peek() >= '0' && peek() <= '9') ++position_;
      return position_ > first;
    };
    if (peek() == '-') ++position_;
    if (peek() == '0') {
      ++position_;
    } else if (!digits()) {
      fail("expected a digit");
    }
    if (peek() == '.') {
      ++position_;
      if (!digits()) fail("expected a digit after '.'");
    }
    if (peek() == 'e' || peek() == 'E') {
      ++position_;
      if (peek() == '+' || peek() == '-') ++position_;
      if (!digits()) fail("expected a digit in the exponent");
    }
    const auto value = parseReal(text_.substr(start, position_ - start));
    if (!value) {
      position_ = start;
      fail("expected a number within the range of double");
    }
    return *value;
  }

  unsigned readHex4() {
    unsigned code = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = peek();
      unsigned digit = 0;
      if (c >= '0' && c <= '9') digit = static_cast<unsigned>(c - '0');
      else if (c >= 'a' && c <= 'f') digit = static_cast<unsigned>(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F') digit = static_cast<unsigned>(c - 'A' + 10);
      else fail("expected four hexadecimal digits after \\u");
      code = code * 16 + digit;
      ++position_;
    }
    return code;
  }

  static void appendUtf8(std::string& out, std::uint32_t code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  std::string readString() {
    ++position_;  // opening quote
    std::string out;
    while (true) {
      if (atEnd()) fail("expected a closing '\"'");
      const char c = text_[position_];
      if (c == '"') {
        ++position_;
        return out;
      }
      if (static_cast<unsigned char>(c) < 0x20) fail("expected an escaped control character in a string");
      ++position_;
      if (c != '\\') {
        out += c;
        continue;
      }
      const char escape = peek();
      ++position_;
      switch (escape) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          std::uint32_t code = readHex4();
          if (code >= 0xD800 && code <= 0xDBFF) {  // a surrogate pair encodes one code point
            if (peek() != '\\' || text_.substr(position_ + 1, 1) != "u") fail("expected a low surrogate \\u escape");
            position_ += 2;
            const std::uint32_t low = readHex4();
            if (low < 0xDC00 || low > 0xDFFF) fail("expected a low surrogate (DC00-DFFF)");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          } else if (code >= 0xDC00 && code <= 0xDFFF) {
            fail("expected a high surrogate before a low one");
          }
          appendUtf8(out, code);
          break;
        }
        default:
          --position_;
          fail("expected a valid escape (\\\" \\\\ \\/ \\b \\f \\n \\r \\t \\uXXXX)");
      }
    }
  }

  std::string_view text_;
  std::string_view sourceName_;
  std::size_t position_ = 0;
};

}  // namespace

JsonValue parseJson(std::string_view text, std::string_view sourceName) {
  return JsonReader(text, sourceName).document();
}

}  // namespace shearjam::io
