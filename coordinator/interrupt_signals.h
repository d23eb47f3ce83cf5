// SIGINT, SIGTERM and SIGUSR1 as a request to stop cleanly: while an
// InterruptSignals lives, they set a flag (a render polls it between
// tiles) instead of killing the process. SIGUSR1 is what Slurm sends
// ahead of a time limit (`--signal=B:USR1@120`), so a requeued job resumes
// from its journal.
#pragma once

namespace bdlc {

class InterruptSignals {
 public:
  InterruptSignals();   // installs the handlers
  ~InterruptSignals();  // restores the previous ones
  InterruptSignals(const InterruptSignals&) = delete;
  InterruptSignals& operator=(const InterruptSignals&) = delete;

  // The first signal received, 0 while none was.
  int received() const;
};

// `bdlc render` and `bdlc coordinator` exit with this after a clean stop.
inline constexpr int kExitInterrupted = 75;  // EX_TEMPFAIL: run again with --resume

}  // namespace bdlc
