#include "coordinator/sweep_progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include <fmt/format.h>

namespace bdlc {
namespace {

std::string Clock(double seconds) {
  int s = int(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}:{:02d}:{:02d}", s / 3600, s / 60 % 60, s % 60)
                   : fmt::format("{}:{:02d}", s / 60, s % 60);
}

}  // namespace

void SweepPace::Add(const PlannedRun& run, double seconds) {
  for (Sum* sum : {&kinds_[run.scene + "/" + run.method], &methods_[run.method], &families_[run.lightcuts], &all_}) {
    sum->seconds += seconds;
    sum->work += run.work;
  }
}

double SweepPace::Estimate(const PlannedRun& run) const {
  auto kind = kinds_.find(run.scene + "/" + run.method);
  auto method = methods_.find(run.method);
  for (const Sum* sum : {kind != kinds_.end() ? &kind->second : nullptr,
                         method != methods_.end() ? &method->second : nullptr, &families_[run.lightcuts], &all_})
    if (sum && sum->work > 0) return sum->seconds / sum->work * run.work;
  return 0;
}

double SecondsLeft(const std::vector<PlannedRun>& plan, size_t next, const SweepPace& pace, double running) {
  double left = 0;
  for (size_t i = next; i < plan.size(); ++i) {
    double t = pace.Estimate(plan[i]);
    left += i == next ? std::max(t - running, 0.0) : t;
  }
  return left;
}

SweepProgress::SweepProgress(std::vector<PlannedRun> plan)
    : terminal_(isatty(STDERR_FILENO) != 0), plan_(std::move(plan)), total_(plan_.size()) {
  if (!terminal_) return;
  ticker_ = std::thread([this] {
    std::unique_lock<std::mutex> lock(mu_);
    while (!stop_) {
      wake_.wait_for(lock, std::chrono::seconds(1));
      if (!stop_ && !current_.empty()) Draw();
    }
  });
}

void SweepProgress::Finish() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (stop_) return;
    stop_ = true;
  }
  wake_.notify_all();
  if (ticker_.joinable()) ticker_.join();
  if (terminal_) std::fprintf(stderr, "\n");
}

void SweepProgress::Note(const std::string& text) {
  std::lock_guard<std::mutex> lock(mu_);
  if (terminal_) std::fprintf(stderr, "\r\033[K");
  fmt::print(stderr, "bench: {}\n", text);
  if (terminal_) Draw();
}

void SweepProgress::ExpectNext(const std::string& scene, const std::string& method) const {
  size_t next = kept_ + rendered_;
  if (next >= plan_.size())
    throw std::logic_error(fmt::format("bench: a run of {}/{} beyond the plan's {}", scene, method, plan_.size()));
  if (plan_[next].scene != scene || plan_[next].method != method)
    throw std::logic_error(fmt::format("bench: run {} is {}/{}, the plan says {}/{}", next + 1, scene, method,
                                       plan_[next].scene, plan_[next].method));
}

void SweepProgress::Kept(const std::string& scene, const std::string& method, double seconds) {
  std::lock_guard<std::mutex> lock(mu_);
  ExpectNext(scene, method);
  if (seconds > 0) pace_.Add(plan_[kept_ + rendered_], seconds);
  ++kept_;
  if (terminal_) Draw();
}

void SweepProgress::Start(const std::string& scene, const std::string& method, const std::string& run) {
  std::lock_guard<std::mutex> lock(mu_);
  ExpectNext(scene, method);
  current_ = run;
  current_start_ = std::chrono::steady_clock::now();
  if (terminal_) Draw();
}

void SweepProgress::Done(double seconds) {
  std::lock_guard<std::mutex> lock(mu_);
  if (kept_ + rendered_ < plan_.size()) pace_.Add(plan_[kept_ + rendered_], seconds);
  ++rendered_;
  if (!terminal_)
    fmt::print(stderr, "bench: {}/{} runs ({} kept from before), {} done in {:.1f} s{}\n", kept_ + rendered_, total_,
               kept_, current_, seconds, ToGo(0));
  current_.clear();
  if (terminal_) Draw();
}

double SweepProgress::SecondsToGo() {
  std::lock_guard<std::mutex> lock(mu_);
  return SecondsLeft(plan_, kept_ + rendered_, pace_, 0);
}

std::string SweepProgress::ToGo(double running) const {
  size_t next = kept_ + rendered_;
  double left = SecondsLeft(plan_, next, pace_, running);
  if (next >= total_ || !(left > 0)) return "";
  return ", about " + Clock(left) + " to go";
}

void SweepProgress::Draw() {
  constexpr size_t kWidth = 24;
  size_t filled = total_ ? (kept_ + rendered_) * kWidth / total_ : kWidth;
  std::string bar(std::min(filled, kWidth), '#');
  bar.resize(kWidth, ' ');
  // \033[K: clear what a longer earlier line left.
  double running =
      current_.empty() ? 0 : std::chrono::duration<double>(std::chrono::steady_clock::now() - current_start_).count();
  std::string line = fmt::format("{}/{} runs ({} kept from before)", kept_ + rendered_, total_, kept_);
  if (!current_.empty()) line += fmt::format(", {} {}", current_, Clock(running));
  line += ToGo(running);
  std::fprintf(stderr, "\r[%s] %s\033[K", bar.c_str(), line.c_str());
  std::fflush(stderr);
}

}  // namespace bdlc
