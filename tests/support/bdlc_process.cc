#include "tests/support/bdlc_process.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace bdlc::test {
namespace fs = std::filesystem;

CommandResult Bdlc(const std::string& args) { return Run(std::string(BDLC_BINARY) + " " + args); }

std::string WorkerBinary() {
  return (fs::path(BDLC_BINARY).parent_path().parent_path() / "worker" / "bdlc-worker").string();
}

CommandResult Run(const std::string& command) {
  std::string cmd = command + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, "popen failed: " + cmd};
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

pid_t Spawn(const std::string& command) {
  std::vector<std::string> args = {"/bin/sh", "-c", "exec " + command};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

int WaitExit(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool WaitUntil(const std::function<bool()>& done, std::chrono::seconds limit) {
  auto end = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

std::string WaitForLine(const std::string& path) {
  WaitUntil([&] { return fs::exists(path); });
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

char ProcessState(pid_t pid) {
  std::string line;
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  if (!std::getline(in, line)) return 0;
  // pid (comm) state ...: comm may hold spaces and parentheses.
  size_t close = line.rfind(')');
  return close == std::string::npos || close + 2 >= line.size() ? 0 : line[close + 2];
}

bool Exited(pid_t pid) {
  char state = ProcessState(pid);
  return state == 0 || state == 'Z' || state == 'X';
}

bool Stop(pid_t pid) {
  if (kill(pid, SIGSTOP) != 0) return false;
  // kill() only queues the signal: the process may run on a moment.
  WaitUntil([&] { return ProcessState(pid) == 'T' || Exited(pid); });
  return ProcessState(pid) == 'T';
}

std::string CommandLine(pid_t pid) {
  std::string args = ReadText("/proc/" + std::to_string(pid) + "/cmdline");
  for (char& c : args)
    if (c == '\0') c = ' ';
  return args;
}

std::vector<pid_t> Children(pid_t parent, const std::string& name) {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "stat");
    std::string line;
    if (!std::getline(in, line)) continue;
    // pid (comm) state ppid ...: comm may hold spaces, so split at the last ')'.
    size_t open = line.find('('), close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state;
    pid_t ppid;
    rest >> state >> ppid;
    if (ppid == parent && line.substr(open + 1, close - open - 1) == name.substr(0, 15))
      out.push_back(pid_t(std::stol(pid)));
  }
  return out;
}

}  // namespace bdlc::test
