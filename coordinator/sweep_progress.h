// Progress over a `bdlc bench` sweep: runs done of all, those kept from
// before, the run in progress and the time left (from each kind of run's
// measured pace: a sweep's runs differ in cost by 1000×). On a terminal a one-line
// bar, redrawn every second (a reference's halves can take many minutes);
// otherwise a log line as each run finishes, so CI output stays readable.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <map>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace bdlc {

// A run of the sweep as the time left is estimated: runs of one kind (a
// scene and method) take time in proportion to their work (pixels ×
// samples or eye paths), at the rate the kind's finished runs showed.
struct PlannedRun {
  std::string kind;
  double work = 1;
};

// The seconds the runs from `next` on will take: each at its kind's rate
// in `rates` (kind: seconds, work of its finished runs), else at the rate
// of all finished runs together (a mean run would price a 10 s run like the
// reference half before it: "10:01:51 to go" for a sweep of one hour); the
// run `next`, in progress for `running` seconds, less that.
double SecondsLeft(const std::vector<PlannedRun>& plan, size_t next,
                   const std::map<std::string, std::pair<double, double>>& rates, double running);

class SweepProgress {
 public:
  // The runs in the order they are taken; a bar iff stderr is a terminal.
  explicit SweepProgress(std::vector<PlannedRun> plan);
  ~SweepProgress() { Finish(); }
  void Finish();  // stops redrawing and ends the bar's line; once
  SweepProgress(const SweepProgress&) = delete;
  SweepProgress& operator=(const SweepProgress&) = delete;

  void Note(const std::string& text);  // a line of its own, above the bar
  // The next run of the plan: finished before (not rendered), or rendered
  // now (Start, then Done).
  void Kept();
  void Start(const std::string& run);
  void Done(double seconds);

  size_t kept() const { return kept_; }
  size_t rendered() const { return rendered_; }

 private:
  std::string ToGo(double running_seconds) const;  // under mu_
  void Draw();                                     // under mu_

  const bool terminal_;
  const std::vector<PlannedRun> plan_;
  const size_t total_;
  size_t kept_ = 0, rendered_ = 0;
  std::map<std::string, std::pair<double, double>> rates_;  // kind: seconds, work rendered
  std::string current_;
  std::chrono::steady_clock::time_point current_start_;
  std::mutex mu_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread ticker_;
};

}  // namespace bdlc
