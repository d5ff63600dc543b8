#pragma once
// Typed errors. Library code throws these; only main() turns them into messages and exit codes.
#include <stdexcept>
#include <string>

namespace shearjam {

// Bad user input (case file, command line, configuration file). Exit status 2. The message often
// quotes the input: control characters in it are shown escaped ("\0", "\x1b"), so that a NUL
// byte does not cut the message short nor an escape sequence garble the terminal.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(printable(message)) {}
  explicit InputError(const char* message) : InputError(std::string(message)) {}

 private:
  static std::string printable(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
      const auto u = static_cast<unsigned char>(c);
      if (u >= 0x20 || c == '\n' || c == '\t') {
        out += c;
      } else if (c == '\0') {
        out += "\\0";
      } else {
        static const char hex[] = "0123456789abcdef";
        out += "\\x";
        out += hex[u >> 4];
        out += hex[u & 15];
      }
    }
    return out;
  }
};

// The physics or the integrator could not go on (solver failure, singular matrix, NaN).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A failure inside a right-hand-side or Newton evaluation that a smaller step may cure
// (the integrator maps it to a positive "recoverable" return code).
class RecoverableError : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

}  // namespace shearjam
