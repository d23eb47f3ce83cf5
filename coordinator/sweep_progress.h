// Progress over a `bdlc bench` sweep: runs done of all, those kept from
// before, the run in progress and the time left (from the measured pace of
// runs like each: a sweep's runs differ in cost by 1000×). On a terminal a one-line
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

// A run of the sweep as the time left is estimated: it takes time in
// proportion to its work (pixels × samples, or × eye paths for the
// lightcut methods).
struct PlannedRun {
  std::string scene, method;
  bool lightcuts = false;  // vpl, bdlc, bdlc-kk
  double work = 1;
};

// The pace of a sweep's finished runs (seconds per unit of work), from
// which the rest's time is guessed. Runs differ in cost per unit of work by
// 100× between methods, so a run takes the pace of the closest runs timed:
// its scene and method, else its method on other scenes, else its family
// (lightcut or sampling methods), else all runs. (A mean run would price
// a 10 s run like the reference half before it: "10:01:51 to go" for a
// sweep with half an hour left.)
class SweepPace {
 public:
  void Add(const PlannedRun& run, double seconds);
  double Estimate(const PlannedRun& run) const;  // 0 while no run was timed

 private:
  struct Sum {
    double seconds = 0, work = 0;
  };
  std::map<std::string, Sum> kinds_, methods_;
  Sum families_[2], all_;
};

// The seconds the runs from `next` on will take, the run `next`, in
// progress for `running` seconds, less that.
double SecondsLeft(const std::vector<PlannedRun>& plan, size_t next, const SweepPace& pace, double running);

class SweepProgress {
 public:
  // The runs in the order they are taken; a bar iff stderr is a terminal.
  explicit SweepProgress(std::vector<PlannedRun> plan);
  ~SweepProgress() { Finish(); }
  void Finish();  // stops redrawing and ends the bar's line; once
  SweepProgress(const SweepProgress&) = delete;
  SweepProgress& operator=(const SweepProgress&) = delete;

  void Note(const std::string& text);  // a line of its own, above the bar
  // The next run of the plan, of `scene` and `method` (else a logic_error:
  // the sweep left its plan, and the paces would go to the wrong runs):
  // finished before (not rendered; it took `seconds` then), or rendered now
  // (Start, then Done).
  void Kept(const std::string& scene, const std::string& method, double seconds);
  void Start(const std::string& scene, const std::string& method, const std::string& run);
  void Done(double seconds);

  double SecondsToGo();  // of the runs not yet started
  size_t kept() const { return kept_; }
  size_t rendered() const { return rendered_; }

 private:
  void ExpectNext(const std::string& scene, const std::string& method) const;  // under mu_
  std::string ToGo(double running_seconds) const;  // under mu_
  void Draw();                                     // under mu_

  const bool terminal_;
  const std::vector<PlannedRun> plan_;
  const size_t total_;
  size_t kept_ = 0, rendered_ = 0;
  SweepPace pace_;
  std::string current_;
  std::chrono::steady_clock::time_point current_start_;
  std::mutex mu_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread ticker_;
};

}  // namespace bdlc
