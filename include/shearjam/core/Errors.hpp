#pragma once
// Typed errors. Library code throws these; only main() turns them into messages and exit codes.
#include <stdexcept>
#include <string>

namespace shearjam {

// Bad user input (case file, command line, configuration file). Exit status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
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
