#pragma once
/// error_message_of: the message of the error a call throws, checked to be of the kind expected.

#include <exception>
#include <string>
#include <typeinfo>

#include <gtest/gtest.h>

#include "engine/core/error.h"

namespace sar::test {

/// Runs f and returns what() of the E it throws (by default sar::InputError: bad input); records
/// a test failure (and returns "") when it throws something else or nothing. `input` is shown in
/// the failure message.
template <typename E = InputError, typename F>
std::string error_message_of(F&& f, const std::string& input) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a " << typeid(E).name() << " but a " << typeid(e).name() << ": "
                  << e.what();
    return "";
  }
  ADD_FAILURE() << "no error for:\n" << input;
  return "";
}

}  // namespace sar::test
