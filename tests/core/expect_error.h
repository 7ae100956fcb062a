// Shared by the bad-input tests: run a call that must throw a lastresort::Error.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "lastresort/errors.h"

namespace lastresort::testing {

// Runs f, which must throw Error with `code`; returns the error for more checks.
inline Error expect_error(const std::function<void()>& f, ErrorCode code) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(to_string(e.code()), std::string(to_string(code))) << e.what();
    return e;
  }
  ADD_FAILURE() << "no Error thrown, expected " << to_string(code);
  return Error(ErrorCode::internal, "not thrown");
}

}  // namespace lastresort::testing
