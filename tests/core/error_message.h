#pragma once
// The message of the exception of type E that `f` throws, "" when it throws none: the one
// helper tests use to compare a refusal's line (any other exception escapes to the test).
#include <functional>
#include <string>

#include "core/common/error.h"

namespace bcs_test {

template <class E = bcs::Error>
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

}  // namespace bcs_test
