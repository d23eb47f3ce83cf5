// The `bdlc` executable run as a user runs it, for end-to-end tests.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <functional>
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

// How long a test waits for an event before calling it a hang. Tests wait
// on events (a line, a record count, an exit), never on the clock; this is
// only the guard that ends a wait that would never end, far beyond what a
// slow, loaded machine needs.
inline constexpr std::chrono::seconds kHangLimit{300};

// Polls `done` every 10 ms until it holds (true) or `limit` has passed (false).
bool WaitUntil(const std::function<bool()>& done, std::chrono::seconds limit = kHangLimit);

// The first line of `path` once the file exists (a process writes it whole,
// then renames it); empty if it never appears within kHangLimit.
std::string WaitForLine(const std::string& path);

// The whole of a file; empty when there is none.
std::string ReadText(const std::string& path);

// The state letter of process `pid` from /proc (R, S, D, T when stopped,
// Z when it exited and was not yet waited for); 0 when there is no such
// process.
char ProcessState(pid_t pid);
// Whether `pid` has exited (a zombie, or gone).
bool Exited(pid_t pid);
// Sends SIGSTOP and waits until the process is stopped; false if it exited.
bool Stop(pid_t pid);
// The arguments `pid` was started with, joined by spaces.
std::string CommandLine(pid_t pid);

// The children of `parent` whose command name is `name` (from /proc).
std::vector<pid_t> Children(pid_t parent, const std::string& name);

}  // namespace bdlc::test
