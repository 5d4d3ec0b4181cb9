#pragma once
// Ctrl-C (SIGINT) and SIGTERM must never leave a half-written set of results. Until
// the outputs are written nothing is on disk, so the default action (terminate at once) is right;
// while they are written, DeferInterrupts holds the signal and re-raises it once the last file
// is complete, so the folder has either the previous files or the new complete ones.
#include <csignal>

namespace pdr::experiments {

/// Scope guard: SIGINT and SIGTERM received during its lifetime (in any thread) are recorded by an
/// async-signal-safe handler and re-raised with their default action when the scope ends.
class DeferInterrupts {
 public:
  DeferInterrupts();
  ~DeferInterrupts();
  DeferInterrupts(const DeferInterrupts&) = delete;
  DeferInterrupts& operator=(const DeferInterrupts&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

}  // namespace pdr::experiments
