// The `bdlc` executable run as a user runs it, for end-to-end tests.
#pragma once

#include <filesystem>
#include <string>

namespace bdlc::test {

struct CommandResult {
  int exit_code;       // -1 when the process did not exit normally
  std::string output;  // stdout and stderr
};

// Runs `bdlc ARGS` through the shell and waits for it.
CommandResult Bdlc(const std::string& args);

// A fresh directory under the system's temporary one, named after `tag`
// and this process.
std::filesystem::path TempDir(const std::string& tag);

}  // namespace bdlc::test
