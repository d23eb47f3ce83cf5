#include "coordinator/sweep_progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include <fmt/format.h>

namespace bdlc {
namespace {

std::string Clock(double seconds) {
  int s = int(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}:{:02d}:{:02d}", s / 3600, s / 60 % 60, s % 60)
                   : fmt::format("{}:{:02d}", s / 60, s % 60);
}

}  // namespace

double SecondsLeft(const std::vector<PlannedRun>& plan, size_t next,
                   const std::map<std::string, std::pair<double, double>>& rates, double running) {
  double seconds = 0, work = 0;
  for (const auto& [kind, rate] : rates) seconds += rate.first, work += rate.second;
  double overall = work > 0 ? seconds / work : 0;
  double left = 0;
  for (size_t i = next; i < plan.size(); ++i) {
    auto it = rates.find(plan[i].kind);
    double rate = it != rates.end() && it->second.second > 0 ? it->second.first / it->second.second : overall;
    double t = rate * plan[i].work;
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

void SweepProgress::Kept() {
  std::lock_guard<std::mutex> lock(mu_);
  ++kept_;
  if (terminal_) Draw();
}

void SweepProgress::Start(const std::string& run) {
  std::lock_guard<std::mutex> lock(mu_);
  current_ = run;
  current_start_ = std::chrono::steady_clock::now();
  if (terminal_) Draw();
}

void SweepProgress::Done(double seconds) {
  std::lock_guard<std::mutex> lock(mu_);
  size_t index = kept_ + rendered_;
  if (index < plan_.size()) {
    auto& [s, w] = rates_[plan_[index].kind];
    s += seconds;
    w += plan_[index].work;
  }
  ++rendered_;
  if (!terminal_)
    fmt::print(stderr, "bench: {}/{} runs ({} kept from before), {} done in {:.1f} s{}\n", kept_ + rendered_, total_,
               kept_, current_, seconds, ToGo(0));
  current_.clear();
  if (terminal_) Draw();
}

std::string SweepProgress::ToGo(double running) const {
  size_t next = kept_ + rendered_;
  if (!rendered_ || next >= total_) return "";
  return ", about " + Clock(SecondsLeft(plan_, next, rates_, running)) +
         " to go";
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
