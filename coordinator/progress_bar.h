// A one-line progress display for terminals: tiles, ray throughput, ETA.
// Silent when stderr is not a terminal, so logs and CI output stay clean.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>

namespace bdlc {

class ProgressBar {
 public:
  ProgressBar();  // enabled iff stderr is a terminal
  void Update(size_t done, size_t total, uint64_t rays);
  void Finish();

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace bdlc
