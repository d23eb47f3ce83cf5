// The `bdlc` executable run as a user runs it, for end-to-end tests.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "tests/support/temp_dir.h"  // users of Bdlc() write files

namespace bdlc::test {

struct CommandResult {
  int exit_code;       // -1 when the process did not exit normally
  std::string output;  // stdout and stderr
};

// Runs `bdlc ARGS` through the shell and waits for it.
CommandResult Bdlc(const std::string& args);
// Runs a shell command line and waits for it.
CommandResult Run(const std::string& command);
// The bdlc-worker executable of this build.
std::string WorkerBinary();

// Starts `command` (a shell command line, exec'd so the pid is the
// program's own) in the background.
pid_t Spawn(const std::string& command);
// Waits for `pid`; its exit code, or -1 when a signal ended it.
int WaitExit(pid_t pid);

// The first line of `path` once the file exists (a process writes it whole,
// then renames it), waiting up to 30 s; empty if it never appears.
std::string WaitForLine(const std::string& path);

// The children of `parent` whose command name is `name` (from /proc).
std::vector<pid_t> Children(pid_t parent, const std::string& name);

}  // namespace bdlc::test
