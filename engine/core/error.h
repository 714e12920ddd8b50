#pragma once
/// sar::Error: bad input or a failed operation, with a message that names the place.

#include <stdexcept>
#include <string>

namespace sar {

/// Thrown for bad input (files, flags) and runtime failures; the CLI prints "error: <what()>".
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A failure of the machine rather than of the input (no GL context, a write that failed):
/// the CLI prints "error: <what()>" and exits 1 instead of 2.
class RuntimeFailure : public Error {
 public:
  using Error::Error;
};

/// A located input error: "<file>:<line>: <message>" (line is 1-based; 0 means no line).
inline Error input_error(const std::string& file, int line, const std::string& message) {
  if (line > 0) return Error(file + ":" + std::to_string(line) + ": " + message);
  return Error(file + ": " + message);
}

}  // namespace sar
