// Progress: on a terminal a one-line bar (tiles, workers, ray throughput,
// ETA), redrawn ten times a second; otherwise a log line every 10 s, so
// logs and CI output stay readable.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>

namespace bdlc {

class ProgressBar {
 public:
  // A bar iff stderr is a terminal; nothing at all unless `enabled`.
  explicit ProgressBar(bool enabled = true);
  // `done` of `total` tiles, `restored` of them from a journal (the ETA
  // counts this run's pace only); `rays` traced by this run; `workers`
  // active, or -1 for an in-process render.
  void Update(size_t done, size_t total, uint64_t rays, int workers = -1, size_t restored = 0);
  void Finish();

 private:
  bool enabled_, terminal_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace bdlc
