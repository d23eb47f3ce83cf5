#include "coordinator/local_workers.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include <spdlog/spdlog.h>

extern char** environ;

namespace bdlc {
namespace fs = std::filesystem;

std::string WorkerExecutable() {
  fs::path self = fs::read_symlink("/proc/self/exe").parent_path();
  for (const fs::path& p : {self / "bdlc-worker", self.parent_path() / "worker" / "bdlc-worker"})
    if (fs::exists(p)) return p.string();
  throw std::runtime_error("bdlc-worker not found beside " + self.string() +
                           " (build it: cmake --build --preset release --target bdlc-worker)");
}

LocalWorkers::LocalWorkers(int n, const std::string& address, const std::string& token_file,
                           int threads, const std::string& cache_dir) {
  std::string exe = WorkerExecutable();
  // They log what the render logs, less the info lines each of them would
  // repeat (its frame data's size and load time), unless asked for debug.
  spdlog::level::level_enum level = spdlog::get_level();
  auto name = spdlog::level::to_string_view(level == spdlog::level::info ? spdlog::level::warn : level);
  std::string log_level(name.data(), name.size());
  for (int i = 0; i < n; ++i) {
    std::vector<std::string> args = {exe, "--coordinator", address, "--token-file", token_file,
                                     "--threads", std::to_string(threads), "--cache", cache_dir,
                                     "--name", "local-" + std::to_string(i),
                                     "--parent-pid", std::to_string(getpid()),
                                     "--log-level", log_level,
                                     // Their cache goes with the render: writing the
                                     // frame data there would only cost disk time.
                                     "--no-frame-cache"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid;
    if (int rc = posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ); rc != 0)
      throw std::runtime_error("cannot start " + exe + ": " + std::string(strerror(rc)));
    pids_.push_back(pid);
  }
}

int LocalWorkers::Wait(std::chrono::milliseconds timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!pids_.empty() && std::chrono::steady_clock::now() < deadline) {
    for (size_t i = 0; i < pids_.size();) {
      int status = 0;
      if (waitpid(pids_[i], &status, WNOHANG) == pids_[i]) {
        succeeded_ += WIFEXITED(status) && WEXITSTATUS(status) == 0;
        pids_.erase(pids_.begin() + long(i));
      } else {
        ++i;
      }
    }
    if (!pids_.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return succeeded_;
}

LocalWorkers::~LocalWorkers() {
  for (pid_t pid : pids_) kill(pid, SIGTERM);
  for (pid_t pid : pids_) waitpid(pid, nullptr, 0);
}

}  // namespace bdlc
