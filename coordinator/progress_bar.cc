#include "coordinator/progress_bar.h"

#include <unistd.h>

#include <cstdio>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace bdlc {

ProgressBar::ProgressBar(bool enabled)
    : enabled_(enabled),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void ProgressBar::Update(size_t done, size_t total, uint64_t rays, int workers, size_t restored) {
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  // A terminal redraws at most ten times a second, a log every 10 s; both
  // show the last update.
  auto period = terminal_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(10000);
  if (done < total && now - last_ < period) return;
  if (!terminal_ && done == total) return;  // the "wrote" line follows
  last_ = now;
  double elapsed = std::chrono::duration<double>(now - start_).count();
  double frac = total ? double(done) / total : 1;
  size_t this_run = done - restored, left = total - done;
  double eta = this_run > 0 ? elapsed * double(left) / double(this_run) : 0;
  std::string who = workers >= 0 ? fmt::format("  {} workers", workers) : std::string();
  std::string line = fmt::format("{}/{} tiles{}  {:.2f} Mrays/s  ETA {:02d}:{:02d}", done, total, who,
                                 elapsed > 0 ? double(rays) / elapsed * 1e-6 : 0.0, int(eta) / 60, int(eta) % 60);
  if (!terminal_) {
    spdlog::info("{}", line);
    return;
  }
  constexpr int kWidth = 30;
  std::string bar(size_t(frac * kWidth), '#');
  bar.resize(kWidth, ' ');
  std::fprintf(stderr, "\r[%s] %s ", bar.c_str(), line.c_str());
  std::fflush(stderr);
}

void ProgressBar::Finish() {
  if (enabled_ && terminal_) std::fprintf(stderr, "\n");
}

}  // namespace bdlc
