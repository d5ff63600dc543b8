#pragma once
// Keeps METIS out of the program's signal handling for the length of a scope.
//
// METIS (GKlib) puts its own SIGTERM and SIGABRT handlers in for the length of each call, ones
// that longjmp back to the call's entry, and on return puts the old ones back with one-shot
// semantics (reset to the default action on their first delivery). Unshielded, a SIGTERM inside
// METIS never reached the program's handler; the jump left what the signal interrupted half done
// (srandom's lock taken, which METIS calls on entry, so the next call waited for ever; or a stale
// jump buffer, and glibc's longjmp check aborted); and a SIGTERM just after killed the process.
// So the asynchronous signals stay blocked (pending) inside, the two handlers are put back exactly
// as they were, and only then are the pending signals delivered. tests/test_stop_signals.cpp
// sends such a burst. The synchronous signals (a fault in the call itself) are left alone.
#include <signal.h>

namespace shearjam::linalg::detail {

class MetisSignalShield {
 public:
  MetisSignalShield() {
    sigset_t held;
    sigfillset(&held);
    for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTRAP, SIGSYS, SIGABRT}) sigdelset(&held, s);
    pthread_sigmask(SIG_BLOCK, &held, &previousMask_);
    for (int k = 0; k < 2; ++k) sigaction(kTrapped[k], nullptr, &previousAction_[k]);
  }
  ~MetisSignalShield() {
    for (int k = 0; k < 2; ++k) sigaction(kTrapped[k], &previousAction_[k], nullptr);
    pthread_sigmask(SIG_SETMASK, &previousMask_, nullptr);
  }
  MetisSignalShield(const MetisSignalShield&) = delete;
  MetisSignalShield& operator=(const MetisSignalShield&) = delete;

 private:
  static constexpr int kTrapped[2] = {SIGTERM, SIGABRT};  // GKlib's SIGERR and SIGMEM
  sigset_t previousMask_{};
  struct sigaction previousAction_[2]{};
};

}  // namespace shearjam::linalg::detail
