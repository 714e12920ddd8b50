#pragma once
/// error_message_of: the message of the sar::Error a call throws, for bad-input tests.

#include <exception>
#include <string>

#include <gtest/gtest.h>

#include "engine/core/error.h"

namespace sar::test {

/// Runs f and returns what() of the sar::Error it throws; records a test failure (and returns "")
/// when it throws something else or nothing. `input` is shown in the failure message.
template <typename F>
std::string error_message_of(F&& f, const std::string& input) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a sar::Error: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no error for:\n" << input;
  return "";
}

}  // namespace sar::test
