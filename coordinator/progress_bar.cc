#include "coordinator/progress_bar.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace bdlc {

ProgressBar::ProgressBar()
    : enabled_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_ - std::chrono::seconds(1)) {}

void ProgressBar::Update(size_t done, size_t total, uint64_t rays) {
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  // At most ten redraws a second, but always the last one.
  if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  double elapsed = std::chrono::duration<double>(now - start_).count();
  double frac = total ? double(done) / total : 1;
  constexpr int kWidth = 30;
  std::string bar(size_t(frac * kWidth), '#');
  bar.resize(kWidth, ' ');
  double eta = frac > 0 ? elapsed * (1 - frac) / frac : 0;
  std::fprintf(stderr, "\r[%s] %zu/%zu tiles  %.2f Mrays/s  ETA %02d:%02d ", bar.c_str(), done,
               total, elapsed > 0 ? rays / elapsed * 1e-6 : 0.0, int(eta) / 60, int(eta) % 60);
  std::fflush(stderr);
}

void ProgressBar::Finish() {
  if (enabled_) std::fprintf(stderr, "\n");
}

}  // namespace bdlc
