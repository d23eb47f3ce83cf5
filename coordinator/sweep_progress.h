// Progress over a `bdlc bench` sweep: runs done of all, those kept from
// before, the run in progress and the time left. On a terminal a one-line
// bar, redrawn every second (a reference's halves can take many minutes);
// otherwise a log line as each run finishes, so CI output stays readable.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>

namespace bdlc {

class SweepProgress {
 public:
  explicit SweepProgress(size_t total);  // a bar iff stderr is a terminal
  ~SweepProgress() { Finish(); }
  void Finish();  // stops redrawing and ends the bar's line; once
  SweepProgress(const SweepProgress&) = delete;
  SweepProgress& operator=(const SweepProgress&) = delete;

  void Note(const std::string& text);  // a line of its own, above the bar
  void Kept();                         // a run finished before: not rendered
  void Start(const std::string& run);  // rendering `run`
  void Done(double seconds);           // the run in progress finished

  size_t kept() const { return kept_; }
  size_t rendered() const { return rendered_; }

 private:
  std::string ToGo(double running_seconds) const;  // under mu_
  void Draw();                                     // under mu_

  const bool terminal_;
  const size_t total_;
  size_t kept_ = 0, rendered_ = 0;
  double rendered_seconds_ = 0;
  std::string current_;
  std::chrono::steady_clock::time_point current_start_;
  std::mutex mu_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread ticker_;
};

}  // namespace bdlc
