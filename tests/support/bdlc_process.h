// The `bdlc` executable run as a user runs it, for end-to-end tests.
#pragma once

#include <string>

#include "tests/support/temp_dir.h"  // users of Bdlc() write files

namespace bdlc::test {

struct CommandResult {
  int exit_code;       // -1 when the process did not exit normally
  std::string output;  // stdout and stderr
};

// Runs `bdlc ARGS` through the shell and waits for it.
CommandResult Bdlc(const std::string& args);

}  // namespace bdlc::test
