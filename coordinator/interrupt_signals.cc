#include "coordinator/interrupt_signals.h"

#include <atomic>
#include <csignal>

namespace bdlc {
namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGUSR1};
std::atomic<int> g_received{0};
struct sigaction g_previous[3];

void OnSignal(int sig) {
  int none = 0;
  g_received.compare_exchange_strong(none, sig);
}

}  // namespace

InterruptSignals::InterruptSignals() {
  g_received = 0;
  struct sigaction sa = {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &sa, &g_previous[i]);
}

InterruptSignals::~InterruptSignals() {
  for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &g_previous[i], nullptr);
}

int InterruptSignals::received() const { return g_received.load(); }

}  // namespace bdlc
