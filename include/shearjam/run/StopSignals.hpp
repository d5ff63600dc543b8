#pragma once
// The signals that a shell or a batch scheduler sends to stop a run (SIGINT, SIGTERM, SIGHUP,
// SIGXCPU) while it integrates: the first one only sets a flag, which the protocol reads after
// every step (it then stops there and the run writes its summary, README "Outputs"). A repeat
// within a second counts as the same request: GNU timeout, a scheduler and a terminal's Ctrl-C
// often signal both the process and its group, and one request must not become "stop at once".
// A SIGINT or SIGTERM more than a second after the first ends the process at once. (SIGPIPE is
// ignored for the whole process, main.cpp: a closed stdout or stderr must not end a simulation.)
// Every output is written atomically, so that
// no stop can leave a partial file.
#include <csignal>
#include <iterator>

namespace shearjam::app {

class StopSignals {
 public:
  StopSignals();   // installs the handlers
  // Restores the previous ones, unless a stop was requested: a repeat of that request inside the
  // window (GNU timeout's second SIGTERM, a millisecond later) can arrive while the process writes
  // its last files and exits, and must still be the same request, not the default action.
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The first stop signal received since construction, 0 if none.
  static int received();

  // The signals handled, in this order.
  static constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGXCPU};
  // How long a repeat of a stop signal counts as the same request.
  static constexpr long kRepeatWindowNanoseconds = 1000000000L;

 private:
  struct sigaction previous_[std::size(kSignals)]{};
};

// The usual exit status of a process stopped by `signal`: 128 + its number (130, 143, 129, 152).
inline int exitStatusFor(int signal) { return 128 + signal; }

// "SIGINT", "SIGTERM", "SIGHUP", "SIGXCPU", or "signal N".
const char* stopSignalName(int signal);

}  // namespace shearjam::app
