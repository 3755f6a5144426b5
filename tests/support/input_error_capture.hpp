#pragma once
// Capturing the InputError a call must throw, for tests that check its file, key path and line.
#include <gtest/gtest.h>

#include "aiauv/io/input_error.hpp"

namespace aiauv::test {

/// Runs f, which must throw an InputError, and returns it (a test failure if it does not).
template <typename F>
InputError catchInputError(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", "", -1, "");
}

}  // namespace aiauv::test
