#pragma once
// A loader refuses a file with an InputError that names the file, the line and the problem.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"

namespace codrive::test {

/// load(path) throws InputError for `path` at `line` with `what` in its message.
template <class Load>
void expectInputError(Load&& load, const std::string& path, int line, const std::string& what) {
  try {
    load(path);
    ADD_FAILURE() << "accepted " << path << "; expected an error about " << what;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.message().find(what), std::string::npos) << e.what();
  }
}

}  // namespace codrive::test
