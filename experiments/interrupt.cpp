#include "experiments/interrupt.hpp"

#include <atomic>

namespace pdr::experiments {

namespace {
// Lock-free atomics are async-signal-safe; the handler does nothing else.
std::atomic<int> g_pending{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void record_signal(int sig) { g_pending.store(sig); }
}  // namespace

DeferInterrupts::DeferInterrupts() {
  g_pending.store(0);
  struct sigaction sa {};
  sa.sa_handler = record_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // writes in progress continue instead of failing with EINTR
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

DeferInterrupts::~DeferInterrupts() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
  if (const int sig = g_pending.exchange(0); sig != 0) std::raise(sig);
}

}  // namespace pdr::experiments
