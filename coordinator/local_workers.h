// bdlc-worker processes on this machine, for `bdlc render --workers N`.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace bdlc {

// The bdlc-worker executable beside the running bdlc: the same folder
// when installed, ../worker/ in a build tree. Throws when neither exists.
std::string WorkerExecutable();

class LocalWorkers {
 public:
  // Starts `n` workers of `threads` threads each (0: all) against
  // `address`, reading the token from `token_file`. They exit when this
  // process does, however it ends (--parent-pid).
  LocalWorkers(int n, const std::string& address, const std::string& token_file, int threads,
               const std::string& cache_dir);
  // Terminates (SIGTERM) the workers still running and reaps them.
  ~LocalWorkers();
  LocalWorkers(const LocalWorkers&) = delete;
  LocalWorkers& operator=(const LocalWorkers&) = delete;

  // Waits up to `timeout` for every worker to exit; returns how many exited 0.
  int Wait(std::chrono::milliseconds timeout);
  bool AllExited() const { return pids_.empty(); }

 private:
  std::vector<pid_t> pids_;
  int succeeded_ = 0;
};

}  // namespace bdlc
