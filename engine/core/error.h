#pragma once
/// The three kinds of failure, which the CLI tells apart by type: bad input (exit status 2), a
/// failure of the machine (exit status 1), and a broken invariant — a bug in sar, which is
/// neither the user's fault nor the machine's (reported as an internal error, exit status 1).

#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sar {

/// What InputError and RuntimeFailure share: a one-line message that names the place; the CLI
/// prints "error: <what()>". Not thrown itself: a failure is one of the two.
class Error : public std::runtime_error {
 protected:
  using std::runtime_error::runtime_error;
};

/// Bad input — a file, flag or value the user gave: "error: <what()>", exit status 2.
class InputError : public Error {
 public:
  explicit InputError(const std::string& message) : Error(message) {}
};

/// A failure of the machine rather than of the input (no GL context, a write that failed):
/// "error: <what()>", exit status 1.
class RuntimeFailure : public Error {
 public:
  explicit RuntimeFailure(const std::string& message) : Error(message) {}
};

/// A broken invariant: code called against its contract. Not an Error: no user can fix it.
class LogicError : public std::logic_error {
 public:
  explicit LogicError(const std::string& message) : std::logic_error(message) {}
};

/// A located input error: "<file>:<line>: <message>" (line is 1-based; 0 means no line).
inline InputError input_error(const std::string& file, int line, const std::string& message) {
  if (line > 0) return InputError(file + ":" + std::to_string(line) + ": " + message);
  return InputError(file + ": " + message);
}

/// Text with its control characters written as escapes (\n, \t, \r, \xHH), so that a message
/// echoing user text (a name with a newline in it) stays one line.
inline std::string one_line(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) {
      out += ch;
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (ch == '\r') {
      out += "\\r";
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  return out;
}

}  // namespace sar
