#pragma once
// The message of the demfem::Error a call throws, checked for its status;
// a test failure (and "") when it throws none.
#include <gtest/gtest.h>

#include <string>

#include "demfem/base/status.hpp"

namespace demfem::test {

template <class F>
std::string thrown_message(F&& f, Status expected = Status::InvalidInput) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), expected) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no demfem::Error thrown";
  return {};
}

}  // namespace demfem::test
