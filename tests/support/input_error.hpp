// The message of the InputError a call throws, for tests that compare whole messages.
#pragma once

#include <string>

#include "ssltool/core/error.hpp"

namespace ssl::test {

/// What f() throws as an InputError, or "(no error)" when it returns.
template <class F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace ssl::test
